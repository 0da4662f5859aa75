// The view pass (internal): one camera's picture of the world into a viewport of the bound
// framebuffer. The moving things first (the vehicle hides much of the ground behind it), the
// plants, the ground, the sky where nothing else is, then the translucent markers and dust.
#pragma once

#include <memory>
#include <optional>

#include "dust_renderer.h"
#include "marker_renderer.h"
#include "rcvsim/render/renderer.h"
#include "scene_batch.h"
#include "terrain_mesh.h"
#include "vegetation_renderer.h"
#include "view.h"

namespace rcvsim::render {

/// Draws views of one scene; every view of a frame shares what `prepare` uploaded.
class ViewPass {
 public:
  /// Builds the programs, the ground's mesh, the plants and the batch for what moves.
  static Result<std::unique_ptr<ViewPass>> create(const RendererSettings& settings,
                                                  const Heightfield& ground,
                                                  const Scenery& scenery);
  ~ViewPass();
  ViewPass(const ViewPass&) = delete;
  ViewPass& operator=(const ViewPass&) = delete;

  /// Sun, sky and fog for every program, the dust and the markers.
  Status setLight(const SceneLight& light);
  /// This frame's moving things, dust and objectives, and the time the plants sway at.
  void prepare(const DrawList& scene, const SimSnapshot& snapshot, double time);
  /// Clears `viewport` (GL, lower-left origin) of the bound framebuffer to the fog's colour,
  /// the sky below the horizon, and its depth to the far plane. Pictures put there after it
  /// with depth 0 (the HUD compositor's) are left as they are by draw().
  void clear(const Rect& viewport) const;
  /// Draws `camera` into `viewport` of the bound framebuffer, cleared first.
  void draw(const ViewCamera& camera, bool small, const Rect& viewport, DrawCounters& counters);

 private:
  ViewPass(const RendererSettings& settings, const Heightfield& ground, const Scenery& scenery);
  Status buildPrograms();
  void buildSkyDome();
  void useCamera(GLuint program, const ViewCamera& camera) const;
  void drawSky(const ViewCamera& camera, DrawCounters& counters) const;

  double pixel_error_;
  double dust_overdraw_;
  GLuint lit_ = 0, ground_ = 0, plant_ = 0, sky_ = 0, sun_ = 0;
  GLuint empty_vao_ = 0;
  GLuint dome_vao_ = 0, dome_vbo_ = 0, dome_ibo_ = 0;
  GLsizei dome_indices_ = 0;
  std::optional<TerrainMesh> terrain_;
  std::optional<SceneBatch> batch_;
  std::optional<VegetationRenderer> vegetation_;
  DustRenderer dust_;
  MarkerRenderer markers_;  // the objectives' zones, beacons and target chevrons
  float time_ = 0.0f;
  Eigen::Vector3f fog_colour_ = Eigen::Vector3f::Zero();
};

}  // namespace rcvsim::render
