// The HUD compositor (internal): over the screen's picture, the small windows' pictures copied
// texel for texel into their slots, the active view's miniature, and the overlay's quads
// (slot frames and labels, the readout, the feeds' badges).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "gl_util.h"
#include "rcvsim/hud/hud.h"

namespace rcvsim::render {

/// Composes the HUD on a screen of one size.
class HudCompositor {
 public:
  /// A picture to copy: `from` (GL, lower-left origin, same size as `to`) of `texture` goes to
  /// `to` on the screen.
  struct Copy {
    GLuint texture = 0;  ///< where the picture is
    Rect from;           ///< its rectangle there (GL)
    Rect to;             ///< the slot's rectangle on the screen (GL)
  };

  /// Builds the programs for a `width` x `height` screen.
  static Result<std::unique_ptr<HudCompositor>> create(int width, int height);
  ~HudCompositor();
  HudCompositor(const HudCompositor&) = delete;
  HudCompositor& operator=(const HudCompositor&) = delete;

  /// Copies each picture into its slot of the bound framebuffer, one quad each, at depth 0:
  /// a view drawn after it draws around the pictures.
  void copyPictures(std::span<const Copy> copies, DrawCounters& counters);
  /// Scales `from` of `framebuffer` into `to` of the same framebuffer (both GL rectangles).
  void miniature(GLuint framebuffer, const Rect& from, const Rect& to) const;
  /// Blends the overlay's quads over the bound framebuffer.
  void overlay(const std::vector<HudQuad>& quads, DrawCounters& counters);

 private:
  HudCompositor(int width, int height);
  struct QuadVertex {
    float x, y;
    uint32_t rgba;
  };
  // a screen-pixel rectangle as two triangles
  static void pushQuad(std::vector<QuadVertex>& out, const HudQuad& q);
  void upload(const std::vector<QuadVertex>& vertices);

  int width_, height_;
  GLuint quad_ = 0, image_ = 0;
  GLuint vao_ = 0, vbo_ = 0;
  std::vector<QuadVertex> vertices_;  // scratch
};

}  // namespace rcvsim::render
