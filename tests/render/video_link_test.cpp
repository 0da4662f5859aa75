// The camera feeds' radio link: delay, the bandwidth budget and its rate control, packet loss
// as frozen blocks, single-feed mode, analogue fading, failed cameras and the transparent link,
// all on synthetic pictures that carry their frame number in big blocks that survive JPEG.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <vector>

#include "rcvsim/render/video_link.h"

namespace rcvsim {
namespace {

constexpr int kWidth = 256;
constexpr int kHeight = 144;
// the frame number's bits along the top, one 32-pixel block each
constexpr int kBits = 8;
constexpr int kBitSide = 32;

// A camera picture for frame `number`: the number's bits as black and white blocks along the
// top, below a colour pattern that scrolls every frame and a moving disc.
Image cameraImage(int number, int width = kWidth, int height = kHeight) {
  Image image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* pixel = image.at(x, y);
      pixel[3] = 255;
      if (y < kBitSide && x < kBits * kBitSide) {
        const uint8_t level = (number >> (x / kBitSide) & 1) ? 255 : 0;
        pixel[0] = pixel[1] = pixel[2] = level;
        continue;
      }
      const int dx = x - (40 + 5 * number) % width, dy = y - height * 5 / 8;
      if (dx * dx + dy * dy < 24 * 24) {
        pixel[0] = 230, pixel[1] = 40, pixel[2] = 40;
        continue;
      }
      pixel[0] = uint8_t((2 * x + 7 * number) & 255);
      pixel[1] = uint8_t((3 * y + 5 * number) & 255);
      pixel[2] = uint8_t((4 * (x ^ y) + 3 * number) & 255);
    }
  }
  return image;
}

int luma(const uint8_t* pixel) {
  return (77 * pixel[0] + 150 * pixel[1] + 29 * pixel[2]) >> 8;
}

// The frame number a picture carries, read from the middle of each block that fits.
int frameNumber(const Image& image) {
  int number = 0;
  for (int bit = 0; bit < kBits && (bit + 1) * kBitSide <= image.width; ++bit) {
    int sum = 0, count = 0;
    for (int y = kBitSide / 4; y < kBitSide * 3 / 4; ++y) {
      for (int x = bit * kBitSide + kBitSide / 4; x < (bit + 1) * kBitSide - kBitSide / 4; ++x) {
        sum += luma(image.at(x, y));
        ++count;
      }
    }
    if (sum / count > 128) number |= 1 << bit;
  }
  return number;
}

// The last frame that has arrived at `time` over a link `latency_s` long.
int lastArrived(const std::vector<double>& capture_times, double time, double latency_s) {
  int last = -1;
  for (int n = 0; n < int(capture_times.size()); ++n) {
    if (capture_times[size_t(n)] + latency_s <= time) last = n;
  }
  return last;
}

// A digital link with no delay, no loss and room for anything, which each test narrows.
LinkSnapshot digitalLink() {
  LinkSnapshot link;
  link.settings.kind = LinkKind::Digital;
  link.settings.latency_ms = 0.0;
  link.settings.jitter_ms = 0.0;
  link.settings.frame_rate = 25.0;
  link.bandwidth_bps = 1e12;
  return link;
}

LinkSnapshot analogueLink(double quality) {
  LinkSnapshot link;
  link.settings.kind = LinkKind::Analogue;
  link.quality = quality;
  return link;
}

std::unique_ptr<VideoLink> makeLink(int feeds) {
  Result<std::unique_ptr<VideoLink>> link = VideoLink::create(feeds);
  EXPECT_TRUE(link.ok()) << link.describeErrors();
  return std::move(link).value();
}

// Drives a link as the renderer does: each step every due feed sends its next picture, then
// the link updates. It remembers when each feed captured each frame number.
struct Driver {
  VideoLink& link;
  std::vector<std::vector<double>> capture_times;

  explicit Driver(VideoLink& video_link)
      : link(video_link), capture_times(size_t(video_link.feeds())) {}

  void step(double time, const LinkSnapshot& snapshot, int active) {
    for (int feed = 0; feed < link.feeds(); ++feed) {
      if (!link.due(feed, time, snapshot, active)) continue;
      std::vector<double>& times = capture_times[size_t(feed)];
      link.send(feed, cameraImage(int(times.size())), time, snapshot, active);
      times.push_back(time);
    }
    link.update(time, snapshot, active);
  }
  // steps of 10 ms from `from` to `to` (both included)
  void run(double from, double to, const LinkSnapshot& snapshot, int active) {
    for (int i = int(std::lround(from * 100)); i <= int(std::lround(to * 100)); ++i) {
      step(i / 100.0, snapshot, active);
    }
  }
};

bool sameRow(const Image& a, const Image& b, int y) {
  return std::memcmp(a.at(0, y), b.at(0, y), size_t(a.width) * 4) == 0;
}

TEST(VideoLink, ShowsTheFrameCapturedOneLatencyAgo) {
  std::unique_ptr<VideoLink> link = makeLink(1);
  LinkSnapshot snapshot = digitalLink();
  snapshot.settings.latency_ms = 125.0;
  Driver driver(*link);
  for (int i = 0; i <= 150; ++i) {
    const double t = i / 100.0;
    driver.step(t, snapshot, 0);
    EXPECT_FALSE(link->due(0, t, snapshot, 0)) << "a second frame in the same slot at " << t;
    const std::vector<double>& times = driver.capture_times[0];
    const int expected = lastArrived(times, t, 0.125);
    const FeedView& view = link->view(0);
    if (expected < 0) {
      EXPECT_TRUE(view.image.rgba.empty()) << t;
      EXPECT_EQ(view.state, FeedState::Waiting) << t;
      continue;
    }
    ASSERT_EQ(view.image.width, kWidth);
    EXPECT_EQ(frameNumber(view.image), expected) << t;
    EXPECT_EQ(view.state, FeedState::Live) << t;
    EXPECT_NEAR(view.age_s, t - times[size_t(expected)], 1e-9) << t;
    EXPECT_GE(view.age_s, 0.125) << t;
  }
  // 25 frames a second over 1.5 s, slots 0 to 37
  EXPECT_EQ(driver.capture_times[0].size(), 38u);
  EXPECT_EQ(link->stats(0).frames_sent, 38u);
}

// What a single feed looks like after the rate control has settled on a budget.
struct Settled {
  double mean_bytes = 0.0;  // over the last 10 frames
  double psnr = 0.0;        // of the last frame against the camera's picture
  int quality = 0;
  int divisor = 0;
};

Settled settleAt(double bandwidth_bps) {
  std::unique_ptr<VideoLink> link = makeLink(1);
  LinkSnapshot snapshot = digitalLink();
  snapshot.bandwidth_bps = bandwidth_bps;
  constexpr int kFrames = 40;
  Settled settled;
  for (int n = 0; n < kFrames; ++n) {
    const double t = n / 25.0 + 0.001;
    EXPECT_TRUE(link->due(0, t, snapshot, 0));
    link->send(0, cameraImage(n), t, snapshot, 0);
    link->update(t + 1.0, snapshot, 0);
    if (n >= kFrames - 10) settled.mean_bytes += double(link->stats(0).last_frame_bytes) / 10;
  }
  settled.psnr = psnr(link->view(0).image, cameraImage(kFrames - 1));
  settled.quality = link->stats(0).quality;
  settled.divisor = link->stats(0).scale_divisor;
  return settled;
}

TEST(VideoLink, LowerBandwidthGivesSmallerFramesAndLowerPsnr) {
  const Settled wide = settleAt(4e6), narrow = settleAt(3e5);
  std::cout << "4 Mbit/s: " << wide.mean_bytes << " B, " << wide.psnr << " dB, quality "
            << wide.quality << ", 1/" << wide.divisor << "; 300 kbit/s: " << narrow.mean_bytes
            << " B, " << narrow.psnr << " dB, quality " << narrow.quality << ", 1/"
            << narrow.divisor << "\n";
  EXPECT_LT(narrow.mean_bytes, wide.mean_bytes / 2);
  // the narrow budget is 1500 bytes a frame and the rate control keeps to it
  EXPECT_LT(narrow.mean_bytes, 1.25 * 1500);
  EXPECT_LT(wide.mean_bytes, 1.25 * 20000);
  EXPECT_LT(narrow.psnr, wide.psnr - 3.0);
}

TEST(VideoLink, ActiveFeedGetsThreeFifthsOfTheBudget) {
  std::unique_ptr<VideoLink> link = makeLink(3);
  LinkSnapshot snapshot = digitalLink();
  // 3000 bytes a frame for the active feed, 1000 for each of the others
  snapshot.bandwidth_bps = 1e6;
  Driver driver(*link);
  driver.run(0.0, 2.0, snapshot, 0);
  const double active = double(link->stats(0).last_frame_bytes);
  EXPECT_NEAR(active, 3000, 900);
  for (int feed = 1; feed < 3; ++feed) {
    EXPECT_NEAR(double(link->stats(feed).last_frame_bytes), 1000, 300) << feed;
  }
}

TEST(VideoLink, LostPacketsFreezeBandsOfThePreviousFrame) {
  std::unique_ptr<VideoLink> lossy = makeLink(1), clean = makeLink(1);
  LinkSnapshot lossy_link = digitalLink(), clean_link = digitalLink();
  lossy_link.loss = 0.5;
  Image previous;
  int frozen_frames = 0;
  for (int n = 0; n < 60; ++n) {
    const double t = n / 25.0 + 0.001;
    const uint64_t revision = lossy->view(0).revision;
    lossy->send(0, cameraImage(n), t, lossy_link, 0);
    clean->send(0, cameraImage(n), t, clean_link, 0);
    lossy->update(t + 0.02, lossy_link, 0);
    clean->update(t + 0.02, clean_link, 0);
    const Image& shown = lossy->view(0).image;
    const Image& sent = clean->view(0).image;
    ASSERT_EQ(sent.width, kWidth);
    if (!previous.rgba.empty()) {
      for (int y = 0; y < kHeight; ++y) EXPECT_FALSE(sameRow(sent, previous, y)) << n << " " << y;
    }
    if (lossy->view(0).revision == revision) continue;
    if (previous.rgba.empty()) {
      previous = shown;
      continue;
    }
    // every row is the frame's own or, where its packet was lost, the previous frame's
    int frozen_rows = 0;
    for (int y = 0; y < kHeight; ++y) {
      const bool own = sameRow(shown, sent, y);
      const bool kept = sameRow(shown, previous, y);
      EXPECT_TRUE(own || kept) << n << " " << y;
      frozen_rows += own ? 0 : 1;
    }
    if (frozen_rows > 0 && frozen_rows < kHeight) ++frozen_frames;
    previous = shown;
  }
  EXPECT_GE(frozen_frames, 3);
  EXPECT_GT(lossy->stats(0).packets_lost, 0u);
  EXPECT_GT(lossy->stats(0).frames_lost, 0u);
  EXPECT_EQ(clean->stats(0).packets_lost, 0u);
  EXPECT_EQ(clean->stats(0).frames_lost, 0u);
}

TEST(VideoLink, AWholeLossFreezesTheFrameThenShowsNoSignal) {
  std::unique_ptr<VideoLink> link = makeLink(1);
  LinkSnapshot snapshot = digitalLink();
  Driver driver(*link);
  driver.run(0.0, 0.5, snapshot, 0);
  link->update(0.505, snapshot, 0);
  ASSERT_EQ(link->view(0).state, FeedState::Live);
  const Image frozen = link->view(0).image;
  const uint64_t revision = link->view(0).revision;
  const double last_capture = driver.capture_times[0].back();

  for (const bool cut : {false, true}) {
    LinkSnapshot lost = snapshot;
    lost.loss = cut ? 0.0 : 1.0;
    lost.connected = !cut;
    const double from = cut ? 2.12 : 0.51;
    const uint64_t sent = link->stats(0).frames_sent;
    driver.run(from, from + 0.8, lost, 0);
    EXPECT_EQ(link->view(0).state, FeedState::Live);
    driver.run(from + 0.81, from + 1.5, lost, 0);
    EXPECT_EQ(link->view(0).state, FeedState::NoSignal);
    EXPECT_GT(link->stats(0).frames_sent, sent + 30);
    if (!cut) {
      EXPECT_EQ(link->view(0).revision, revision);
      EXPECT_EQ(link->view(0).image.rgba, frozen.rgba);
      EXPECT_NEAR(link->view(0).age_s, 2.01 - last_capture, 1e-9);
    }
    // the link comes back
    driver.run(from + 1.51, from + 1.6, snapshot, 0);
    EXPECT_EQ(link->view(0).state, FeedState::Live);
    EXPECT_GT(link->view(0).revision, revision);
  }
  EXPECT_GT(link->stats(0).frames_lost, 60u);
}

TEST(VideoLink, SingleFeedCarriesOnlyTheActiveCamera) {
  std::unique_ptr<VideoLink> link = makeLink(3);
  LinkSnapshot snapshot = digitalLink();
  snapshot.settings.latency_ms = 50.0;
  Driver driver(*link);
  driver.run(0.0, 0.5, snapshot, 0);
  std::vector<Image> before;
  for (int feed = 0; feed < 3; ++feed) {
    ASSERT_EQ(link->view(feed).state, FeedState::Live) << feed;
    before.push_back(link->view(feed).image);
  }

  snapshot.settings.single_feed = true;
  const uint64_t sent_1 = link->stats(1).frames_sent, sent_0 = link->stats(0).frames_sent;
  for (int i = 51; i <= 130; ++i) {
    const double t = i / 100.0;
    EXPECT_FALSE(link->due(1, t, snapshot, 0));
    EXPECT_FALSE(link->due(2, t, snapshot, 0));
    driver.step(t, snapshot, 0);
  }
  EXPECT_EQ(link->stats(1).frames_sent, sent_1);
  EXPECT_GT(link->stats(0).frames_sent, sent_0 + 15);
  EXPECT_EQ(link->view(0).state, FeedState::Live);
  for (int feed = 1; feed < 3; ++feed) {
    const FeedView& view = link->view(feed);
    EXPECT_EQ(view.state, FeedState::Stale) << feed;
    ASSERT_EQ(view.image.rgba.size(), before[size_t(feed)].rgba.size());
    // grey, at about 60 % of the picture's brightness
    for (size_t i = 0; i < view.image.rgba.size(); i += 4) {
      const uint8_t* pixel = &view.image.rgba[i];
      ASSERT_TRUE(pixel[0] == pixel[1] && pixel[1] == pixel[2]) << feed << " " << i;
      ASSERT_NEAR(pixel[0], 0.6 * luma(&before[size_t(feed)].rgba[i]), 2.0) << feed << " " << i;
    }
  }

  // the switch to feed 1 at 1.31 s waits for the key frame at 2 s
  for (int i = 131; i < 200; ++i) {
    const double t = i / 100.0;
    EXPECT_FALSE(link->due(1, t, snapshot, 1)) << t;
    driver.step(t, snapshot, 1);
    EXPECT_EQ(link->view(1).state, FeedState::Waiting) << t;
    EXPECT_EQ(link->view(0).state, FeedState::Stale) << t;
  }
  EXPECT_EQ(link->stats(1).frames_sent, sent_1);
  EXPECT_TRUE(link->due(1, 2.0, snapshot, 1));
  driver.run(2.0, 2.04, snapshot, 1);
  EXPECT_EQ(link->view(1).state, FeedState::Waiting);
  driver.run(2.05, 2.2, snapshot, 1);
  EXPECT_EQ(link->view(1).state, FeedState::Live);
  EXPECT_GT(link->stats(1).frames_sent, sent_1);
  EXPECT_EQ(frameNumber(link->view(1).image), lastArrived(driver.capture_times[1], 2.2, 0.05));
}

// Three links fed the same pictures at the same times; their views after each step.
TEST(VideoLink, SameInputsGiveIdenticalPicturesAndAnotherSeedOthers) {
  std::vector<std::unique_ptr<VideoLink>> links;
  for (int i = 0; i < 3; ++i) links.push_back(makeLink(3));
  LinkSnapshot snapshot = digitalLink();
  snapshot.settings.latency_ms = 80.0;
  snapshot.settings.jitter_ms = 30.0;
  snapshot.loss = 0.3;
  snapshot.bandwidth_bps = 1.5e6;
  const uint64_t seeds[3] = {7, 7, 8};
  int differing_steps = 0;
  std::vector<int> frames(3, 0);
  for (int i = 0; i <= 300; ++i) {
    const double t = i / 100.0;
    std::vector<Image> images(3);
    for (int feed = 0; feed < 3; ++feed) {
      if (!links[0]->due(feed, t, snapshot, 0)) continue;
      images[size_t(feed)] = cameraImage(frames[size_t(feed)]++);
    }
    // the second link is called in another order and more often: nothing may follow the calls
    for (int k = 0; k < 3; ++k) {
      snapshot.seed = seeds[k];
      for (int i_feed = 0; i_feed < 3; ++i_feed) {
        const int feed = k == 1 ? 2 - i_feed : i_feed;
        if (images[size_t(feed)].rgba.empty()) continue;
        ASSERT_TRUE(links[size_t(k)]->due(feed, t, snapshot, 0));
        links[size_t(k)]->send(feed, images[size_t(feed)], t, snapshot, 0);
        if (k == 1) links[size_t(k)]->send(feed, images[size_t(feed)], t, snapshot, 0);
      }
    }
    bool differs = false;
    for (int k = 0; k < 3; ++k) {
      snapshot.seed = seeds[k];
      links[size_t(k)]->update(t, snapshot, 0);
    }
    for (int feed = 0; feed < 3; ++feed) {
      const FeedView &a = links[0]->view(feed), &b = links[1]->view(feed);
      ASSERT_EQ(a.image.rgba, b.image.rgba) << t << " " << feed;
      ASSERT_EQ(a.revision, b.revision);
      ASSERT_EQ(a.state, b.state);
      differs = differs || a.image.rgba != links[2]->view(feed).image.rgba;
    }
    differing_steps += differs ? 1 : 0;
  }
  EXPECT_GT(differing_steps, 50);
  for (int k = 0; k < 3; ++k) {
    snapshot.seed = seeds[k];
    links[size_t(k)]->update(10.0, snapshot, 0);
  }
  for (int feed = 0; feed < 3; ++feed) {
    const FeedStats &a = links[0]->stats(feed), &b = links[1]->stats(feed);
    EXPECT_EQ(a.packets_lost, b.packets_lost);
    EXPECT_EQ(a.frames_lost, b.frames_lost);
    EXPECT_EQ(a.bytes_sent, b.bytes_sent);
    EXPECT_GT(a.packets_lost, 0u);
    // every frame sent was shown or lost
    EXPECT_EQ(a.frames_sent, a.frames_shown + a.frames_lost) << feed;
    EXPECT_EQ(a.frames_sent, 76u);
  }
}

TEST(VideoLink, JitterNeverShowsAnOlderFrame) {
  std::unique_ptr<VideoLink> link = makeLink(1);
  LinkSnapshot snapshot = digitalLink();
  snapshot.settings.jitter_ms = 100.0;
  Driver driver(*link);
  int shown = -1;
  for (int i = 0; i <= 300; ++i) {
    driver.step(i / 100.0, snapshot, 0);
    if (link->view(0).image.rgba.empty()) continue;
    const int number = frameNumber(link->view(0).image);
    EXPECT_GE(number, shown) << i;
    shown = number;
  }
  link->update(10.0, snapshot, 0);
  const FeedStats& stats = link->stats(0);
  // frames overtaken on the way are dropped, never shown late
  EXPECT_GT(stats.frames_lost, 5u);
  EXPECT_EQ(stats.frames_sent, stats.frames_shown + stats.frames_lost);
  EXPECT_EQ(stats.packets_lost, 0u);
}

// The picture an analogue link shows of frame 3 captured at 0.25 s.
Image analoguePicture(double quality, uint64_t seed = 1) {
  std::unique_ptr<VideoLink> link = makeLink(1);
  LinkSnapshot snapshot = analogueLink(quality);
  snapshot.seed = seed;
  link->send(0, cameraImage(3), 0.25, snapshot, 0);
  EXPECT_EQ(link->stats(0).frames_shown, 1u);
  return link->view(0).image;
}

TEST(VideoLink, AnalogueFadesWithTheSignal) {
  const Image source = cameraImage(3);
  EXPECT_EQ(analoguePicture(1.0).rgba, source.rgba);
  const double good = psnr(analoguePicture(0.8), source), poor = psnr(analoguePicture(0.3), source);
  std::cout << "analogue PSNR: " << good << " dB at 0.8, " << poor << " dB at 0.3\n";
  EXPECT_LT(poor, good - 6.0);
  EXPECT_GT(good, 25.0);
  EXPECT_EQ(analoguePicture(0.3, 5).rgba, analoguePicture(0.3, 5).rgba);
  EXPECT_NE(analoguePicture(0.3, 5).rgba, analoguePicture(0.3, 6).rgba);

  // no signal: grey snow, unrelated to the picture
  const Image snow = analoguePicture(0.0);
  EXPECT_LT(psnr(snow, source), 12.0);
  int far = 0;
  for (size_t i = 0; i < snow.rgba.size(); i += 4) {
    EXPECT_TRUE(snow.rgba[i] == snow.rgba[i + 1] && snow.rgba[i + 1] == snow.rgba[i + 2]);
    far += std::abs(snow.rgba[i] - luma(&source.rgba[i])) > 40 ? 1 : 0;
  }
  EXPECT_GT(far, kWidth * kHeight / 2);
}

TEST(VideoLink, AnalogueHasNoDelayButKeepsTheFrameCap) {
  std::unique_ptr<VideoLink> link = makeLink(1);
  const LinkSnapshot snapshot = analogueLink(0.9);
  Driver driver(*link);
  driver.run(0.0, 1.0, snapshot, 0);
  EXPECT_EQ(link->stats(0).frames_sent, 26u);
  EXPECT_EQ(frameNumber(link->view(0).image), 25);
  EXPECT_EQ(link->view(0).state, FeedState::Live);
  // a receiver that has lost the signal shows snow, and NO SIGNAL after the timeout
  LinkSnapshot lost = snapshot;
  lost.connected = false;
  driver.run(1.01, 1.5, lost, 0);
  EXPECT_EQ(link->view(0).state, FeedState::Live);
  EXPECT_LT(psnr(link->view(0).image, cameraImage(int(driver.capture_times[0].size()) - 1)), 12);
  driver.run(1.51, 2.2, lost, 0);
  EXPECT_EQ(link->view(0).state, FeedState::NoSignal);
}

TEST(VideoLink, FailedCameraIsNeverDueAndShowsNoSignal) {
  std::unique_ptr<VideoLink> link = makeLink(2);
  LinkSnapshot snapshot = digitalLink();
  snapshot.failed_cameras = 1u << 1;
  Driver driver(*link);
  for (int i = 0; i <= 150; ++i) {
    EXPECT_FALSE(link->due(1, i / 100.0, snapshot, 0));
    driver.step(i / 100.0, snapshot, 0);
  }
  EXPECT_EQ(link->stats(1).frames_sent, 0u);
  EXPECT_EQ(link->view(1).state, FeedState::NoSignal);
  EXPECT_TRUE(link->view(1).image.rgba.empty());
  EXPECT_EQ(link->view(0).state, FeedState::Live);

  // a camera that fails later keeps its last frame under NO SIGNAL
  snapshot.failed_cameras = 1u << 0;
  const uint64_t sent = link->stats(0).frames_sent;
  driver.run(1.51, 2.0, snapshot, 0);
  EXPECT_EQ(link->stats(0).frames_sent, sent);
  EXPECT_EQ(link->view(0).state, FeedState::NoSignal);
  EXPECT_EQ(link->view(0).image.width, kWidth);
  EXPECT_GT(link->stats(1).frames_sent, 10u);
}

TEST(VideoLink, OffIsTransparent) {
  std::unique_ptr<VideoLink> link = makeLink(2);
  LinkSnapshot snapshot;
  snapshot.failed_cameras = 3;
  snapshot.connected = false;
  for (int n = 0; n < 3; ++n) {
    const Image image = cameraImage(n);
    EXPECT_TRUE(link->due(1, 0.5, snapshot, 0));
    link->send(1, image, 0.5, snapshot, 0);
    const FeedView& view = link->view(1);
    EXPECT_EQ(view.image.rgba, image.rgba);
    EXPECT_EQ(view.state, FeedState::Live);
    EXPECT_EQ(view.revision, uint64_t(n + 1));
    EXPECT_EQ(view.age_s, 0.0);
  }
  link->update(0.75, snapshot, 0);
  EXPECT_EQ(link->view(1).age_s, 0.25);
  EXPECT_EQ(link->view(1).state, FeedState::Live);
  EXPECT_EQ(link->stats(1).frames_shown, 3u);
}

TEST(VideoLink, BadInputsAreIgnoredWithoutCrashing) {
  EXPECT_FALSE(VideoLink::create(-1).ok());
  std::unique_ptr<VideoLink> none = makeLink(0);
  EXPECT_FALSE(none->due(0, 0.0, digitalLink(), 0));
  EXPECT_TRUE(none->view(0).image.rgba.empty());

  std::unique_ptr<VideoLink> link = makeLink(1);
  LinkSnapshot snapshot = digitalLink();
  const Image image = cameraImage(0);
  link->send(-1, image, 0.0, snapshot, 0);
  link->send(5, image, 0.0, snapshot, 0);
  link->send(0, Image{}, 0.0, snapshot, 0);
  link->send(0, Image{4, 4, std::vector<uint8_t>(7)}, 0.0, snapshot, 0);
  link->send(0, image, std::nan(""), snapshot, 0);
  EXPECT_FALSE(link->due(0, std::nan(""), snapshot, 0));
  EXPECT_EQ(link->view(5).revision, 0u);
  EXPECT_EQ(link->stats(0).frames_sent, 0u);
  link->update(std::nan(""), snapshot, 0);

  LinkSnapshot no_rate = snapshot;
  no_rate.settings.frame_rate = 0.0;
  EXPECT_FALSE(link->due(0, 0.0, no_rate, 0));
  link->send(0, image, 0.0, no_rate, 0);
  EXPECT_EQ(link->stats(0).frames_sent, 0u);

  // no bandwidth: the frame is lost; then a smaller camera picture is shown at its own size
  LinkSnapshot no_bandwidth = snapshot;
  no_bandwidth.bandwidth_bps = 0.0;
  link->send(0, image, 0.0, no_bandwidth, 0);
  EXPECT_EQ(link->stats(0).frames_lost, 1u);
  link->send(0, cameraImage(1), 0.1, snapshot, 0);
  link->send(0, cameraImage(2, 128, 72), 0.2, snapshot, 0);
  link->update(0.3, snapshot, 0);
  EXPECT_EQ(link->view(0).image.width, 128);
  EXPECT_EQ(frameNumber(link->view(0).image), 2);

  // frames that cannot arrive in time do not pile up: at most 16 are on the air
  LinkSnapshot slow = snapshot;
  slow.settings.latency_ms = 60000.0;
  Driver driver(*link);
  driver.run(1.0, 4.0, slow, 0);
  EXPECT_EQ(link->stats(0).frames_sent, 3u + 76u);
  EXPECT_EQ(link->stats(0).frames_lost, 1u + 76u - 16u);
}

TEST(VideoLink, EncodeAndDecodeTimesOfA256x144Feed) {
  std::unique_ptr<VideoLink> link = makeLink(1);
  LinkSnapshot snapshot = digitalLink();
  snapshot.bandwidth_bps = 4e6;
  std::vector<double> encode_ms, decode_ms;
  for (int n = 0; n < 50; ++n) {
    const double t = n / 25.0 + 0.001;
    const Image image = cameraImage(n);
    link->send(0, image, t, snapshot, 0);
    link->update(t + 1.0, snapshot, 0);
    encode_ms.push_back(link->stats(0).encode_ms);
    decode_ms.push_back(link->stats(0).decode_ms);
  }
  EXPECT_EQ(link->stats(0).frames_shown, 50u);
  std::nth_element(encode_ms.begin(), encode_ms.begin() + 25, encode_ms.end());
  std::nth_element(decode_ms.begin(), decode_ms.begin() + 25, decode_ms.end());
  std::cout << "256x144 at quality " << link->stats(0).quality << ", "
            << link->stats(0).last_frame_bytes << " B: median encode " << encode_ms[25]
            << " ms, decode " << decode_ms[25] << " ms\n";
  RecordProperty("encode_ms", std::to_string(encode_ms[25]));
  RecordProperty("decode_ms", std::to_string(decode_ms[25]));
}

}  // namespace
}  // namespace rcvsim
