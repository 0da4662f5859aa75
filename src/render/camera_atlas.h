// The small windows' atlas (internal). Every small view renders into its own region of one
// atlas per frame parity: llvmpipe finishes all pending work whenever a texture it rendered
// into gets bound for sampling, so one atlas costs one such wait per frame instead of one per
// camera. A frame shows the pictures the previous frame drew, like a video feed.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rcvsim/hud/hud.h"
#include "render_target.h"

namespace rcvsim::render {

/// Two atlases of `views` regions of one size side by side, drawn into on alternate frames.
class CameraAtlas {
 public:
  CameraAtlas() = default;
  /// Atlases for `views` regions of `width` x `height`.
  CameraAtlas(int views, int width, int height);

  /// GL viewport (lower-left origin) of a view's region.
  Rect region(int view) const { return {view * width_, 0, width_, height_}; }
  /// The atlas frame `frame` draws into.
  const RenderTarget& drawnIn(int64_t frame) const { return targets_[size_t(frame & 1)]; }
  /// Notes that frame `frame` drew `view` into its atlas.
  void markDrawn(int64_t frame, int view) { drawn_[size_t(frame & 1)][size_t(view)] = frame; }
  /// True when frame `frame` drew `view` into its atlas.
  bool wasDrawn(int64_t frame, int view) const {
    return frame >= 0 && drawn_[size_t(frame & 1)][size_t(view)] == frame;
  }
  /// A view's picture out of a read-back atlas (its rows run top down, GL's bottom up).
  Image picture(const Image& atlas_image, int view) const;
  int width() const { return width_; }    ///< a region's width (px)
  int height() const { return height_; }  ///< a region's height (px)

 private:
  std::array<RenderTarget, 2> targets_;
  std::array<std::vector<int64_t>, 2> drawn_;  // [parity][view]: frame last drawn in
  int width_ = 0, height_ = 0;
};

}  // namespace rcvsim::render
