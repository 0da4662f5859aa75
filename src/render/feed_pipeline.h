// The feed pipeline (internal): the radio link's video side. Each camera due a picture is
// captured (the active one at the link's capture size, the others in the atlas), read back on
// the next frame when the rasteriser is done with it, sent across the link (VideoLink: the codec,
// the delay, the loss), and what has arrived is shown (FeedScreen).
#pragma once

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "camera_atlas.h"
#include "feed_screen.h"
#include "rcvsim/core/snapshot.h"
#include "render_target.h"

namespace rcvsim::render {

/// The cameras' feeds through one video link.
class FeedPipeline {
 public:
  /// A pipeline for `cameras` feeds whose active feed is captured `feed_width` wide at the
  /// screen's aspect.
  static Result<std::unique_ptr<FeedPipeline>> create(int cameras, int feed_width, int screen_width,
                                                      int screen_height);
  ~FeedPipeline();
  FeedPipeline(const FeedPipeline&) = delete;
  FeedPipeline& operator=(const FeedPipeline&) = delete;

  /// Sends the pictures captured last frame (now rasterised) from the main capture and from
  /// `last_atlas` (the atlas the last frame drew), and delivers what arrived by the snapshot's
  /// time.
  void exchange(const SimSnapshot& snapshot, int active_feed, const CameraAtlas& atlas,
                const RenderTarget& last_atlas);
  /// True when `feed` sends a picture taken now: the caller draws it (the active feed into
  /// mainCapture(), the others into the atlas) and it is read back and sent next frame.
  bool captureDue(int feed, const SimSnapshot& snapshot, int active_feed);
  /// Where the active feed's picture is drawn.
  const RenderTarget& mainCapture() const { return main_capture_; }
  /// Fills the bound framebuffer's GL rectangle `full` with `feed`'s picture (black before one).
  void drawMain(int feed, const Rect& full);
  /// Each camera's picture in its slot, (camera, GL rectangle); black until a first arrives.
  void drawSlots(std::span<const std::pair<int, Rect>> slots);
  /// The badge of every feed, by camera index.
  std::vector<FeedBadge> badges() const { return screen_->badges(); }
  /// The link the pictures cross.
  const VideoLink& link() const { return screen_->link(); }

 private:
  FeedPipeline(std::unique_ptr<FeedScreen> screen, GLuint program, int cameras, int width,
               int height);
  struct Capture {
    int feed = -1;      // the camera; -1: nothing captured
    double time = 0.0;  // simulation time of the picture
  };
  std::unique_ptr<FeedScreen> screen_;
  GLuint program_ = 0;
  RenderTarget main_capture_;         // the active camera at the link's capture size
  Capture main_pending_;              // drawn last frame into main_capture_, read this frame
  std::vector<double> slot_pending_;  // by camera: capture time of last frame's atlas picture
};

}  // namespace rcvsim::render
