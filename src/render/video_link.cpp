#include "rcvsim/render/video_link.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "jpeg_codec.h"
#include "link_picture.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/core/random.h"

namespace rcvsim {

using link::boxDownscale;
using link::degradeAnalogue;
using link::greyOut;
using link::widenRow;

namespace {

// the rate control's range of JPEG qualities and sizes
constexpr int kStartQuality = 75;
constexpr int kMinQuality = 5;
constexpr int kMaxQuality = 90;
constexpr int kHighQuality = 85;
constexpr int kMaxDivisor = 4;
// a radio packet, a 4:2:0 MCU row, and the frames a feed may have on the air at once
constexpr size_t kPacketBytes = 1200;
constexpr int kBandRows = 16;
constexpr size_t kMaxInFlight = 16;
// the main view's part of the budget when other feeds share it
constexpr double kActiveShare = 0.6;
// larger camera images and more feeds are refused, not allocated
constexpr int kMaxSide = link::JpegCodec::kMaxSide;
constexpr int kMaxFeeds = 64;
constexpr int kFailedCameraBits = kMaxLinkCameras;

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// negative and NaN settings count as none
double nonNegative(double value) {
  return value > 0.0 ? value : 0.0;
}

bool validImage(const Image& image) {
  return image.width > 0 && image.height > 0 && image.width <= kMaxSide &&
         image.height <= kMaxSide && image.rgba.size() == size_t(image.width) * image.height * 4;
}

bool cameraFailed(uint32_t failed_cameras, int feed) {
  return feed < kFailedCameraBits && (failed_cameras >> feed & 1u) != 0;
}

// the frame-rate slot a capture time falls in: the schedule depends on the time alone
std::optional<int64_t> captureSlot(double time, double frame_rate) {
  if (!(frame_rate > 0.0)) return std::nullopt;
  const double slot = std::floor(time * frame_rate);
  if (!std::isfinite(slot) || std::abs(slot) > 1e15) return std::nullopt;
  return int64_t(slot);
}

// the first key frame after `time`
double nextKeyFrame(double time, double interval) {
  if (!(interval > 0.0) || !std::isfinite(interval)) return time;
  return (std::floor(time / interval) + 1.0) * interval;
}

// every artefact of a frame is drawn from its own stream, so it depends on what was captured
// when, never on the order of calls
SplitMix64 frameRandom(uint64_t seed, int feed, int64_t slot) {
  StateHasher hasher;
  hasher.add(seed);
  hasher.add(uint64_t(feed));
  hasher.add(uint64_t(slot));
  return SplitMix64(hasher.value());
}

// A frame on the air.
struct InFlight {
  bool used = false;
  int64_t slot = 0;
  double capture_time = 0.0;
  double arrival_time = 0.0;
  int width = 0;  // the camera's size; the JPEG may be smaller
  int height = 0;
  std::vector<uint8_t> jpeg;
  std::vector<uint8_t> lost_packets;  // 1 per packet that did not arrive
};

// One camera's side of the link.
struct Feed {
  FeedView view;
  FeedStats stats;
  std::array<InFlight, kMaxInFlight> in_flight;
  std::optional<int64_t> captured_slot;  // the last frame the camera sent
  std::optional<int64_t> shown_slot;     // the frame on view
  double shown_capture_time = 0.0;
  double last_arrival_time = 0.0;
  // a feed shows nothing until a frame arrives, sent no sooner than key_frame_time
  bool started = false;
  bool awaiting_frame = true;
  double key_frame_time = -std::numeric_limits<double>::infinity();
  bool greyed = false;  // the view holds a stale frame already greyed
  int quality = kStartQuality;
  int divisor = 1;
};

// The rate control: quality follows the byte target in bounded steps; at the floor the size
// halves, at high quality and well under the target it doubles again.
void adjustRate(Feed& feed, size_t bytes, double target_bytes) {
  const double ratio = target_bytes / double(std::max<size_t>(bytes, 1));
  int quality = int(std::lround(feed.quality * std::clamp(std::sqrt(ratio), 0.75, 1.25)));
  if (ratio > 1.1) quality = std::max(quality, feed.quality + 1);
  if (ratio < 0.9) quality = std::min(quality, feed.quality - 1);
  if (feed.quality <= kMinQuality && ratio < 1.0 && feed.divisor < kMaxDivisor) {
    feed.divisor *= 2;
  } else if (feed.quality >= kHighQuality && ratio > 2.0 && feed.divisor > 1) {
    feed.divisor /= 2;
  }
  feed.quality = std::clamp(quality, kMinQuality, kMaxQuality);
}

}  // namespace

struct VideoLink::Impl {
  link::JpegCodec codec;
  std::vector<Feed> feeds;
  std::optional<int> tracked_active;  // the active feed as last seen
  // buffers every frame reuses
  std::vector<uint8_t> encoded, lost_packets, lost_rows;

  explicit Impl(link::JpegCodec jpeg) : codec(std::move(jpeg)) {}

  bool valid(int feed) const { return feed >= 0 && feed < int(feeds.size()); }
  double share(const LinkSnapshot& link, int feed, int active) const;
  void follow(double time, const LinkSnapshot& link, int active);
  void goStale(Feed& feed);
  void dropInFlight(Feed& feed);
  void showFrame(Feed& feed, double capture_time, double arrival_time, bool signal);
  void sendAnalogue(int index, const Image& image, double time, const LinkSnapshot& link,
                    int64_t slot);
  void sendDigital(int index, const Image& image, double time, const LinkSnapshot& link, int active,
                   int64_t slot);
  void deliverArrived(Feed& feed, double time);
  void deliver(Feed& feed, const InFlight& frame);
  void markLostRows(const InFlight& frame);
  void compose(Feed& feed, const InFlight& frame);
  void refreshState(int index, double time, const LinkSnapshot& link, int active);
};

// The budget of one feed: the main view gets 60 % (all of it in single-feed mode), the other
// cameras that send split the rest.
double VideoLink::Impl::share(const LinkSnapshot& link, int feed, int active) const {
  const double bandwidth = link.bandwidth_bps;
  if (!(bandwidth > 0.0) || !std::isfinite(bandwidth)) return 0.0;
  if (link.settings.single_feed) return feed == active ? bandwidth : 0.0;
  int sending = 0;
  for (int i = 0; i < int(feeds.size()); ++i)
    sending += cameraFailed(link.failed_cameras, i) ? 0 : 1;
  if (sending == 0) return 0.0;
  const bool has_active = valid(active) && !cameraFailed(link.failed_cameras, active);
  if (!has_active || sending == 1) return bandwidth / sending;
  return feed == active ? kActiveShare * bandwidth
                        : (1.0 - kActiveShare) * bandwidth / (sending - 1);
}

// Notes the feeds' first use and, in single-feed mode, a switch of the active feed: the feeds
// left go stale, the one chosen waits for its next key frame.
void VideoLink::Impl::follow(double time, const LinkSnapshot& link, int active) {
  for (Feed& feed : feeds) {
    if (feed.started) continue;
    feed.started = true;
    feed.key_frame_time = time;
  }
  const LinkKind kind = link.settings.kind;
  const bool single = link.settings.single_feed && kind != LinkKind::Off;
  if (single && tracked_active && *tracked_active != active && valid(active)) {
    Feed& chosen = feeds[size_t(active)];
    chosen.awaiting_frame = true;
    // an analogue receiver locks on at once; a digital stream starts at a key frame
    chosen.key_frame_time =
        kind == LinkKind::Digital ? nextKeyFrame(time, link.settings.key_frame_interval_s) : time;
  }
  tracked_active = active;
  if (!single) return;
  for (int i = 0; i < int(feeds.size()); ++i) {
    if (i != active && feeds[size_t(i)].view.state != FeedState::Stale) goStale(feeds[size_t(i)]);
  }
}

void VideoLink::Impl::goStale(Feed& feed) {
  dropInFlight(feed);
  feed.view.state = FeedState::Stale;
  if (feed.greyed || feed.view.image.rgba.empty()) return;
  greyOut(feed.view.image);
  feed.greyed = true;
  ++feed.view.revision;
}

// frames that will never be shown count as lost
void VideoLink::Impl::dropInFlight(Feed& feed) {
  for (InFlight& frame : feed.in_flight) {
    if (!frame.used) continue;
    frame.used = false;
    ++feed.stats.frames_lost;
  }
}

// Books a new picture in the view; `signal` says whether it carried a picture at all (snow
// does not), which keeps the feed live.
void VideoLink::Impl::showFrame(Feed& feed, double capture_time, double arrival_time, bool signal) {
  ++feed.view.revision;
  ++feed.stats.frames_shown;
  feed.greyed = false;
  feed.shown_capture_time = capture_time;
  if (!signal) return;
  feed.last_arrival_time = arrival_time;
  feed.awaiting_frame = false;
}

// An analogue picture has no codec and no delay: it is degraded and shown at once. Its
// "encode" time is the degradation's.
void VideoLink::Impl::sendAnalogue(int index, const Image& image, double time,
                                   const LinkSnapshot& link, int64_t slot) {
  Feed& feed = feeds[size_t(index)];
  const Clock::time_point start = Clock::now();
  // dust scatters the signal further
  const double quality = link.connected ? std::clamp(link.quality, 0.0, 1.0) *
                                              (1.0 - 0.5 * std::clamp(link.dust, 0.0, 1.0))
                                        : 0.0;
  SplitMix64 random = frameRandom(link.seed, index, slot);
  degradeAnalogue(image, time, quality, random, feed.view.image);
  feed.stats.encode_ms = millisecondsSince(start);
  ++feed.stats.frames_sent;
  feed.shown_slot = slot;
  showFrame(feed, time, time, quality > 0.0);
}

// Encodes a frame at the feed's rate-control settings and puts its packets on the air; a frame
// whose first packet is lost (or that finds no link or no budget) never arrives.
void VideoLink::Impl::sendDigital(int index, const Image& image, double time,
                                  const LinkSnapshot& link, int active, int64_t slot) {
  Feed& feed = feeds[size_t(index)];
  FeedStats& stats = feed.stats;
  ++stats.frames_sent;
  const double bandwidth = share(link, index, active);
  if (bandwidth <= 0.0) {
    ++stats.frames_lost;
    return;
  }
  const Clock::time_point start = Clock::now();
  const bool encoded_ok = codec.encode(image, feed.divisor, feed.quality, encoded);
  stats.encode_ms = millisecondsSince(start);
  stats.quality = feed.quality;
  stats.scale_divisor = feed.divisor;
  if (!encoded_ok) {
    ++stats.frames_lost;
    return;
  }
  stats.bytes_sent += encoded.size();
  stats.last_frame_bytes = encoded.size();
  adjustRate(feed, encoded.size(), bandwidth / 8.0 / link.settings.frame_rate);

  SplitMix64 random = frameRandom(link.seed, index, slot);
  const double jitter_s = nonNegative(link.settings.jitter_ms) / 1000.0 * random.uniform();
  lost_packets.resize((encoded.size() + kPacketBytes - 1) / kPacketBytes);
  for (uint8_t& lost : lost_packets) lost = random.uniform() < link.loss ? 1 : 0;
  if (!link.connected || lost_packets[0]) {
    ++stats.frames_lost;
    return;
  }
  // the oldest frame on the air makes room: the queue stays bounded
  InFlight* frame = &feed.in_flight[0];
  for (InFlight& candidate : feed.in_flight) {
    if (!candidate.used || (frame->used && candidate.slot < frame->slot)) frame = &candidate;
    if (!frame->used) break;
  }
  if (frame->used) ++stats.frames_lost;
  frame->used = true;
  frame->slot = slot;
  frame->capture_time = time;
  frame->width = image.width;
  frame->height = image.height;
  frame->arrival_time = time + nonNegative(link.settings.latency_ms) / 1000.0 + jitter_s +
                        double(encoded.size()) * 8.0 / bandwidth;
  frame->jpeg.swap(encoded);
  frame->lost_packets.swap(lost_packets);
}

// Shows the frames that have arrived by `time` in the order they were captured; one that
// arrives after a newer frame was shown is dropped.
void VideoLink::Impl::deliverArrived(Feed& feed, double time) {
  for (;;) {
    InFlight* next = nullptr;
    for (InFlight& frame : feed.in_flight) {
      if (frame.used && frame.arrival_time <= time && (!next || frame.slot < next->slot)) {
        next = &frame;
      }
    }
    if (!next) return;
    next->used = false;
    if (feed.shown_slot && next->slot <= *feed.shown_slot) {
      ++feed.stats.frames_lost;
      continue;
    }
    deliver(feed, *next);
  }
}

void VideoLink::Impl::deliver(Feed& feed, const InFlight& frame) {
  const Clock::time_point start = Clock::now();
  const bool decoded_ok = codec.decode(frame.jpeg);
  if (decoded_ok) compose(feed, frame);
  feed.stats.decode_ms = millisecondsSince(start);
  if (!decoded_ok) {
    ++feed.stats.frames_lost;
    return;
  }
  feed.stats.packets_lost +=
      size_t(std::count(frame.lost_packets.begin(), frame.lost_packets.end(), uint8_t(1)));
  feed.shown_slot = frame.slot;
  showFrame(feed, frame.capture_time, frame.arrival_time, true);
}

// The decoded rows each lost packet carried: its share of the scan, widened to whole MCU rows.
void VideoLink::Impl::markLostRows(const InFlight& frame) {
  const int decoded_height = codec.decodedHeight();
  lost_rows.assign(size_t(decoded_height), 0);
  const size_t scan_begin = link::scanStart(frame.jpeg);
  const size_t scan_bytes = std::max<size_t>(frame.jpeg.size() - scan_begin, 1);
  const auto row_of = [&](size_t byte) {
    return byte <= scan_begin ? 0.0
                              : double(byte - scan_begin) * decoded_height / double(scan_bytes);
  };
  for (size_t k = 0; k < frame.lost_packets.size(); ++k) {
    if (!frame.lost_packets[k]) continue;
    const size_t first = k * kPacketBytes;
    const size_t end = std::min(first + kPacketBytes, frame.jpeg.size());
    const int band_begin = int(row_of(first)) / kBandRows * kBandRows;
    const int band_end = (int(std::ceil(row_of(end))) + kBandRows - 1) / kBandRows * kBandRows;
    for (int row = band_begin; row < std::min(band_end, decoded_height); ++row) {
      lost_rows[size_t(row)] = 1;
    }
  }
}

// Scales the decoded frame to the camera's size into the view; the rows of lost packets keep
// the previous picture (frozen blocks) or, with none, repeat the last good row (a smear).
void VideoLink::Impl::compose(Feed& feed, const InFlight& frame) {
  markLostRows(frame);
  Image& shown = feed.view.image;
  const bool has_previous =
      shown.width == frame.width && shown.height == frame.height && !shown.rgba.empty();
  shown.width = frame.width;
  shown.height = frame.height;
  shown.rgba.resize(size_t(frame.width) * frame.height * 4);
  const size_t row_bytes = size_t(frame.width) * 4;
  for (int y = 0; y < frame.height; ++y) {
    const int source_y = int(int64_t(y) * codec.decodedHeight() / frame.height);
    uint8_t* row = shown.at(0, y);
    if (!lost_rows[size_t(source_y)]) {
      widenRow(codec.decoded().data() + size_t(source_y) * codec.decodedWidth() * 4,
               codec.decodedWidth(), row, frame.width);
    } else if (!has_previous && y > 0) {
      std::memcpy(row, row - row_bytes, row_bytes);
    } else if (!has_previous) {
      for (size_t i = 0; i < row_bytes; ++i) row[i] = i % 4 == 3 ? 255 : 128;
    }
  }
}

void VideoLink::Impl::refreshState(int index, double time, const LinkSnapshot& link, int active) {
  Feed& feed = feeds[size_t(index)];
  FeedView& view = feed.view;
  if (feed.view.revision > 0) view.age_s = time - feed.shown_capture_time;
  const LinkSettings& settings = link.settings;
  const double timeout = settings.no_signal_timeout_s;
  if (settings.kind == LinkKind::Off) {
    view.state = FeedState::Live;
  } else if (settings.single_feed && index != active) {
    view.state = FeedState::Stale;
  } else if (cameraFailed(link.failed_cameras, index)) {
    view.state = FeedState::NoSignal;
  } else if (feed.awaiting_frame) {
    view.state = time - feed.key_frame_time <= timeout ? FeedState::Waiting : FeedState::NoSignal;
  } else {
    view.state = time - feed.last_arrival_time <= timeout ? FeedState::Live : FeedState::NoSignal;
  }
}

VideoLink::VideoLink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

VideoLink::~VideoLink() = default;

Result<std::unique_ptr<VideoLink>> VideoLink::create(int feeds) {
  if (feeds < 0 || feeds > kMaxFeeds) {
    std::string message = "a video link carries 0 to 64 feeds, not ";
    message += std::to_string(feeds);
    return Error{"", 0, 0, "feeds", message};
  }
  Result<link::JpegCodec> codec = link::JpegCodec::create();
  if (!codec) return codec.errors();
  auto impl = std::make_unique<Impl>(std::move(codec).value());
  impl->feeds.resize(size_t(feeds));
  return std::unique_ptr<VideoLink>(new VideoLink(std::move(impl)));
}

bool VideoLink::due(int feed, double time, const LinkSnapshot& link, int active_feed) const {
  const Impl& impl = *impl_;
  if (!impl.valid(feed)) return false;
  const LinkSettings& settings = link.settings;
  if (settings.kind == LinkKind::Off) return true;
  if (cameraFailed(link.failed_cameras, feed)) return false;
  const Feed& state = impl.feeds[size_t(feed)];
  if (settings.single_feed) {
    if (feed != active_feed) return false;
    // a switch not yet seen by send or update: its key frame is still to come
    const bool switching = impl.tracked_active && *impl.tracked_active != active_feed;
    if (settings.kind == LinkKind::Digital && switching) return false;
    if (time < state.key_frame_time) return false;
  }
  const std::optional<int64_t> slot = captureSlot(time, settings.frame_rate);
  return slot && (!state.captured_slot || *slot > *state.captured_slot);
}

void VideoLink::send(int feed, const Image& image, double time, const LinkSnapshot& link,
                     int active_feed) {
  Impl& impl = *impl_;
  if (!impl.valid(feed) || !validImage(image) || !std::isfinite(time)) return;
  impl.follow(time, link, active_feed);
  if (!due(feed, time, link, active_feed)) return;
  Feed& state = impl.feeds[size_t(feed)];
  switch (link.settings.kind) {
    case LinkKind::Off:
      state.view.image = image;
      ++state.stats.frames_sent;
      impl.showFrame(state, time, time, true);
      break;
    case LinkKind::Analogue:
      state.captured_slot = captureSlot(time, link.settings.frame_rate);
      impl.sendAnalogue(feed, image, time, link, *state.captured_slot);
      break;
    case LinkKind::Digital:
      state.captured_slot = captureSlot(time, link.settings.frame_rate);
      impl.sendDigital(feed, image, time, link, active_feed, *state.captured_slot);
      break;
  }
  impl.refreshState(feed, time, link, active_feed);
}

void VideoLink::update(double time, const LinkSnapshot& link, int active_feed) {
  Impl& impl = *impl_;
  if (!std::isfinite(time)) return;
  impl.follow(time, link, active_feed);
  for (int i = 0; i < int(impl.feeds.size()); ++i) {
    Feed& feed = impl.feeds[size_t(i)];
    if (link.settings.kind == LinkKind::Off) {
      impl.dropInFlight(feed);
    } else if (!link.settings.single_feed || i == active_feed) {
      impl.deliverArrived(feed, time);
    }
    impl.refreshState(i, time, link, active_feed);
  }
}

const FeedView& VideoLink::view(int feed) const {
  static const FeedView kNoFeed;
  return impl_->valid(feed) ? impl_->feeds[size_t(feed)].view : kNoFeed;
}

const FeedStats& VideoLink::stats(int feed) const {
  static const FeedStats kNoFeed;
  return impl_->valid(feed) ? impl_->feeds[size_t(feed)].stats : kNoFeed;
}

int VideoLink::feeds() const {
  return int(impl_->feeds.size());
}

}  // namespace rcvsim
