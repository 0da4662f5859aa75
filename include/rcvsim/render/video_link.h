// The video side of the radio link: every camera feed is really encoded (TurboJPEG, a motion-JPEG
// link) or degraded as an analogue transmitter's picture is, delayed, thinned to a frame-rate cap
// and a shared bandwidth budget, and damaged by packet loss. CPU only (no GL), so it is tested
// and benchmarked without a context; the renderer feeds it images and shows what it delivers.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "rcvsim/core/link.h"
#include "rcvsim/core/result.h"
#include "rcvsim/render/image.h"

namespace rcvsim {

/// How a feed's picture stands on the operator's side.
enum class FeedState : uint8_t {
  Live,      ///< a frame arrived within the no-signal timeout
  Stale,     ///< single-feed mode: not carried; the last frame is shown greyed
  Waiting,   ///< switched on, waiting for its next key frame
  NoSignal,  ///< nothing arrived for the no-signal timeout (a dropout, a failed camera)
};

/// What the operator's side shows for one feed.
struct FeedView {
  Image image;  ///< the decoded (or degraded) picture; empty before the first
  FeedState state = FeedState::NoSignal;  ///< how it stands
  double age_s = 0.0;                     ///< since the shown frame was captured (s)
  uint64_t revision = 0;                  ///< grows each time `image` changes (for texture uploads)
};

/// What crossed the link for one feed so far.
struct FeedStats {
  uint64_t frames_sent = 0;     ///< frames encoded and put on the link
  uint64_t frames_shown = 0;    ///< frames that arrived and were decoded
  uint64_t frames_lost = 0;     ///< frames lost whole (their first packet lost)
  uint64_t packets_lost = 0;    ///< packets lost inside frames that arrived
  uint64_t bytes_sent = 0;      ///< encoded bytes put on the link
  size_t last_frame_bytes = 0;  ///< size of the last encoded frame
  int quality = 0;              ///< JPEG quality the rate control chose last (1..100)
  int scale_divisor = 1;        ///< the last frame was sent at 1/N of the camera's size
  double encode_ms = 0.0;       ///< wall time of the last encode
  double decode_ms = 0.0;       ///< wall time of the last decode
};

/// One link for a vehicle's cameras; feeds are the camera mounts' indices.
class VideoLink {
 public:
  /// A link for `feeds` cameras; fails when the codec cannot be set up.
  static Result<std::unique_ptr<VideoLink>> create(int feeds);
  ~VideoLink();
  VideoLink(const VideoLink&) = delete;
  VideoLink& operator=(const VideoLink&) = delete;

  /// True when `feed` should send a frame captured at `time` (frame-rate cap, single-feed
  /// mode, a failed camera): the renderer draws only the cameras that are due.
  bool due(int feed, double time, const LinkSnapshot& link, int active_feed) const;
  /// Puts a frame of `feed` captured at `time` on the link (encodes it, or degrades it on an
  /// analogue link). `active_feed` is the camera on the main view (-1: none), which gets the
  /// larger share of the budget and the only one in single-feed mode.
  void send(int feed, const Image& image, double time, const LinkSnapshot& link, int active_feed);
  /// Delivers every frame that has arrived by `time` and ages the rest.
  void update(double time, const LinkSnapshot& link, int active_feed);
  /// What the operator's side shows for `feed` now.
  const FeedView& view(int feed) const;
  /// What crossed the link for `feed`.
  const FeedStats& stats(int feed) const;
  /// Number of feeds.
  int feeds() const;

 private:
  struct Impl;
  explicit VideoLink(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
