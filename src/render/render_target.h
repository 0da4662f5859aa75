// An offscreen picture (internal): a colour texture with a depth buffer, and reading it back.
#pragma once

#include "gl.h"
#include "rcvsim/render/image.h"

namespace rcvsim::render {

/// A framebuffer with an RGBA8 colour texture and a 24-bit depth buffer; cleared to black.
class RenderTarget {
 public:
  RenderTarget() = default;
  /// Makes a `width` x `height` target.
  RenderTarget(int width, int height);
  ~RenderTarget();
  RenderTarget(RenderTarget&& other) noexcept { *this = std::move(other); }
  RenderTarget& operator=(RenderTarget&& other) noexcept;
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  GLuint framebuffer() const { return fbo_; }  ///< 0 for an empty target
  GLuint colour() const { return colour_; }    ///< the colour texture
  int width() const { return width_; }         ///< pixels across
  int height() const { return height_; }       ///< pixels down
  /// The colour texture as an image, top row first (GL's first row is the bottom one).
  Image read() const;

 private:
  void release();
  GLuint fbo_ = 0, colour_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace rcvsim::render
