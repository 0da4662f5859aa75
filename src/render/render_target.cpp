#include "render_target.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace rcvsim::render {

RenderTarget::RenderTarget(int width, int height) : width_(width), height_(height) {
  glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
  glTextureStorage2D(colour_, 1, GL_RGBA8, width, height);
  glCreateRenderbuffers(1, &depth_);
  glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
  glCreateFramebuffers(1, &fbo_);
  glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, colour_, 0);
  glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const float black[4] = {0, 0, 0, 1};
  glClearNamedFramebufferfv(fbo_, GL_COLOR, 0, black);
}

RenderTarget::~RenderTarget() {
  release();
}

RenderTarget& RenderTarget::operator=(RenderTarget&& other) noexcept {
  if (this == &other) return *this;
  release();
  fbo_ = std::exchange(other.fbo_, 0);
  colour_ = std::exchange(other.colour_, 0);
  depth_ = std::exchange(other.depth_, 0);
  width_ = std::exchange(other.width_, 0);
  height_ = std::exchange(other.height_, 0);
  return *this;
}

void RenderTarget::release() {
  if (!fbo_) return;
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &colour_);
  glDeleteRenderbuffers(1, &depth_);
  fbo_ = colour_ = depth_ = 0;
}

Image RenderTarget::read() const {
  Image image{width_, height_, std::vector<uint8_t>(size_t(width_) * height_ * 4)};
  std::vector<uint8_t> flipped(image.rgba.size());
  glGetTextureImage(colour_, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(flipped.size()), flipped.data());
  for (int y = 0; y < height_; ++y)
    std::copy_n(flipped.data() + size_t(height_ - 1 - y) * width_ * 4, size_t(width_) * 4,
                image.at(0, y));
  return image;
}

}  // namespace rcvsim::render
