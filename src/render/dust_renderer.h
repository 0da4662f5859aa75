// Dust and smoke sprites (internal): soft camera-facing discs blended over the opaque scene,
// depth-tested against it but writing no depth.
#pragma once

#include <vector>

#include "gl_util.h"
#include "rcvsim/core/snapshot.h"
#include "view.h"

namespace rcvsim::render {

/// Draws a snapshot's dust in each view. Sprites are culled per view, sorted back to front and
/// blended straight into the bound framebuffer: no offscreen buffer, so nothing the rasteriser
/// wrote is ever sampled and llvmpipe never has to drain its queue for them. The blended
/// fragments are capped per view at `overdraw` times the viewport's pixels: past that, sprites
/// are thinned at random (hashed from their position, so mostly stable from frame to frame) and
/// the kept ones made denser, so the cloud lets through as much light on average as before.
class DustRenderer {
 public:
  /// `light`: colour multiplier (sun and sky); `fog_color` and `fog_density` as the lit program.
  static Result<DustRenderer> create(const Eigen::Vector3f& light, const Eigen::Vector3f& fog_color,
                                     float fog_density);
  DustRenderer() = default;
  DustRenderer(DustRenderer&& other) noexcept { *this = std::move(other); }
  DustRenderer& operator=(DustRenderer&& other) noexcept;
  ~DustRenderer();

  /// Copies the sprites for this frame (once per frame, before the passes).
  void setSprites(const std::vector<DustSnapshot>& dust);
  /// Draws the sprites `camera` sees into the bound framebuffer, after the opaque scene (the
  /// viewport is already set). Leaves blending on and depth writes off.
  void draw(const ViewCamera& camera, int viewport_w, int viewport_h, float overdraw,
            DrawCounters& counters);

 private:
  struct Sprite {
    float position[3];
    float radius;
    float color[4];  // rgb, opacity
  };
  std::vector<Sprite> sprites_;
  struct Candidate {
    float distance;
    int sprite;    // -1: veil_
    float pixels;  // estimated fragments
  };
  void mergeAroundTheEye();
  std::vector<Candidate> order_;  // per pass
  Sprite veil_{};                 // per pass: the sprites around the eye as one
  std::vector<Sprite> visible_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
  GLint view_proj_ = -1, eye_ = -1, near_ = -1;
};

}  // namespace rcvsim::render
