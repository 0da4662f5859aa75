// Internal to src/render: the operator's side of the video link on the GPU. Camera images the
// renderer captured cross the link (rcvsim/render/video_link.h); what arrives is uploaded once
// per new picture and drawn stretched over a slot or the main view.
#pragma once

#include <memory>
#include <vector>

#include "gl.h"
#include "rcvsim/core/result.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/render/video_link.h"

namespace rcvsim::render {

/// The feeds of a vehicle's cameras through one video link.
class FeedScreen {
 public:
  /// A screen for `feeds` cameras, drawing with `program` (shaders::kFeedVertex/kFeedFragment).
  static Result<std::unique_ptr<FeedScreen>> create(int feeds, GLuint program);
  ~FeedScreen();
  FeedScreen(const FeedScreen&) = delete;
  FeedScreen& operator=(const FeedScreen&) = delete;

  /// The link the pictures cross.
  VideoLink& link() { return *link_; }
  /// The link the pictures cross.
  const VideoLink& link() const { return *link_; }
  /// Delivers what has arrived by `time` and uploads the pictures that changed.
  void update(double time, const LinkSnapshot& link, int active_feed);
  /// Draws `feed`'s picture over the GL viewport `gl_rect` of the bound framebuffer; false when
  /// it has none yet (the caller clears the place).
  bool draw(int feed, const Rect& gl_rect);
  /// The badge of every feed, by camera index.
  std::vector<FeedBadge> badges() const;

 private:
  FeedScreen(std::unique_ptr<VideoLink> link, GLuint program);
  struct Texture {
    GLuint id = 0;
    int width = 0, height = 0;
    uint64_t revision = 0;
  };
  std::unique_ptr<VideoLink> link_;
  std::vector<Texture> textures_;
  GLuint program_ = 0;
  GLuint vao_ = 0;
};

}  // namespace rcvsim::render
