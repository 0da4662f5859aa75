// Objective markers in the world (internal): a ribbon on the ground along each zone's outline
// with a faint fill, a beacon above each zone's anchor and a chevron above each open goal's
// target prop, all in the objective's state colour (rcvsim/hud/objective_colours.h), unlit,
// faded by the fog like the scene and blended over it.
#pragma once

#include <vector>

#include "gl_util.h"
#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/snapshot.h"
#include "view.h"

namespace rcvsim::render {

/// Builds the markers' geometry once per frame from the snapshot's objectives (a few hundred to
/// a few thousand vertices) and draws it in each view with two draw calls: the tops of beacons
/// and the chevrons faintly in front of everything, so they read through walls and props, then
/// everything depth-tested against the opaque scene.
class MarkerRenderer {
 public:
  MarkerRenderer() = default;
  ~MarkerRenderer();
  MarkerRenderer(const MarkerRenderer&) = delete;
  MarkerRenderer& operator=(const MarkerRenderer&) = delete;

  /// Keeps a copy of the ground the ribbons and beacons are laid on (CPU only).
  void setGround(const Heightfield& ground);
  /// Builds the GPU program and buffers; `fog_density` as the lit program's. The fog fades the
  /// markers' opacity rather than tinting them: what shows through is fogged already.
  Status build(float fog_density);
  /// Rebuilds the geometry for this frame (once per frame, before the passes).
  void setObjectives(const std::vector<ObjectiveSnapshot>& objectives);
  /// Draws the markers `camera` sees into the bound framebuffer after the opaque scene and the
  /// sky (the viewport already set); `pixel_error` is the terrain's (TerrainMesh::draw), which
  /// sets how far above the drawn ground they must ride. Leaves blending on and depth writes
  /// off.
  void draw(const ViewCamera& camera, float pixel_error, DrawCounters& counters) const;

  /// One marker vertex.
  struct Vertex {
    float place[4];   ///< world position (m); w: offset (m) sideways to the camera, 0 for ground
    uint8_t rgba[4];  ///< colour and opacity (straight alpha)
    float hatch;      ///< 1: diagonal hatching (a no-go fill), 0: solid
  };

 private:
  /// Height (m) of the drawn terrain at a world point: the finest mesh's triangles, not the
  /// bilinear surface, so what lies on it never dips under a crease.
  float groundAt(double x, double y) const;
  void addZone(const ObjectiveSnapshot& objective);
  void addRibbon(const std::vector<Eigen::Vector2d>& line, bool closed, float half_width,
                 uint32_t rgba, uint32_t stripe_rgba, float dash);
  void addFill(const std::vector<Eigen::Vector2d>& ring, uint32_t rgba, bool hatch);
  void addBeacon(const Eigen::Vector2d& at, uint32_t rgba);
  void addChevron(const Vec3& above, uint32_t rgba);

  Heightfield ground_;
  std::vector<Vertex> ground_vertices_;  // ribbons and fills, per frame
  std::vector<Vertex> upright_;          // beacons and chevrons, depth-tested
  std::vector<Vertex> xray_;             // beacon tops and chevrons, in front of everything
  std::vector<Vertex> all_;              // the frame's buffer: xray_, then the rest
  GLsizei xray_count_ = 0, ground_count_ = 0, upright_count_ = 0;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
  GLint view_proj_loc_ = -1, eye_loc_ = -1, xray_loc_ = -1, lift_loc_ = -1;
};

}  // namespace rcvsim::render
