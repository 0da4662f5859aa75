// The HUD over a radio link, headless on llvmpipe: the operator sees what the link delivered,
// in the main view and in each camera's slot, a thinner budget shows as a worse picture, a replay
// shows the same artefacts bit for bit, single-feed mode sends one feed, and a failed camera says
// so.
#include <gtest/gtest.h>

#include "rcvsim/render/renderer.h"
#include "scene_fixture.h"

namespace rcvsim {
namespace {

constexpr int kWidth = 640, kHeight = 360;

std::unique_ptr<Renderer> makeRenderer(const test::TestScene& scene) {
  RendererSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.feed_width = 320;
  Scenery scenery;
  scenery.model = scene.model;
  auto r = Renderer::create(test::headlessContext(), settings, test::testTerrain(), {}, scenery);
  EXPECT_TRUE(r.ok()) << r.describeErrors();
  return r ? std::move(r.value()) : nullptr;
}

LinkSnapshot digital(double kbps, double loss = 0.0) {
  LinkSnapshot link;
  link.settings.kind = LinkKind::Digital;
  link.settings.latency_ms = 50;
  link.settings.jitter_ms = 10;
  link.settings.bandwidth_bps = kbps * 1000;
  link.bandwidth_bps = kbps * 1000;
  link.loss = loss;
  link.seed = 5;
  return link;
}

// the main view (below the camera row) after `frames` frames at 30 Hz with `link`
Image mainViewAfter(Renderer& renderer, test::TestScene& scene, const LinkSnapshot& link,
                    int frames = 40, HudState hud = {}) {
  SimSnapshot snap = scene.snapshot;
  snap.link = link;
  for (int i = 0; i < frames; ++i) {
    snap.time = scene.snapshot.time + i / 30.0;
    renderer.render(snap, hud);
  }
  const int top = renderer.layout().slots[0].h;
  return renderer.readFramebuffer().crop(0, top, kWidth, kHeight - top - 40);
}

TEST(LinkedHud, TheMainViewIsTheDecodedFeedAndAThinnerBudgetLooksWorse) {
  auto scene = test::testScene();
  auto perfect = makeRenderer(*scene), wide = makeRenderer(*scene), thin = makeRenderer(*scene);
  ASSERT_TRUE(perfect && wide && thin);
  const Image truth = mainViewAfter(*perfect, *scene, LinkSnapshot{});
  const Image good = mainViewAfter(*wide, *scene, digital(8000));
  const Image poor = mainViewAfter(*thin, *scene, digital(120));
  const double good_psnr = psnr(truth, good), poor_psnr = psnr(truth, poor);
  // the feed is the same scene, coded: close to the truth, yet not it
  EXPECT_GT(good_psnr, 24.0);
  EXPECT_LT(good_psnr, 60.0);
  EXPECT_LT(poor_psnr, good_psnr - 2.0);
  const FeedStats& wide_front = wide->videoLink()->stats(2);
  const FeedStats& thin_front = thin->videoLink()->stats(2);
  EXPECT_GT(wide_front.frames_shown, 20u);
  EXPECT_LT(thin_front.last_frame_bytes, wide_front.last_frame_bytes / 4);
}

TEST(LinkedHud, EachSlotShowsItsOwnCamerasFeed) {
  auto scene = test::testScene();
  auto direct = makeRenderer(*scene), linked = makeRenderer(*scene);
  ASSERT_TRUE(direct && linked);
  mainViewAfter(*direct, *scene, LinkSnapshot{});
  mainViewAfter(*linked, *scene, digital(8000));
  const Image truth = direct->readFramebuffer(), seen = linked->readFramebuffer();
  for (int v : {0, 1, 3, 4}) {
    SCOPED_TRACE(v);
    const Rect slot = linked->layout().slots[size_t(v)];
    // the camera's picture, coded; it once showed the main feed's sky, clipped by a stale scissor
    EXPECT_GT(psnr(truth.crop(slot.x, slot.y, slot.w, slot.h - 12),
                   seen.crop(slot.x, slot.y, slot.w, slot.h - 12)),
              22.0);
  }
}

// a camera whose link sends 5 pictures a second is drawn on one frame in six at 30 Hz, always
// into the same one of the two atlases: what a station reads of its window (readSlotImage) is
// the picture the link delivered, every frame, not a region of the other atlas left black
TEST(LinkedHud, AStationReadsACamerasWindowAsTheLinkDeliveredIt) {
  auto scene = test::testScene();
  auto direct = makeRenderer(*scene), linked = makeRenderer(*scene);
  ASSERT_TRUE(direct && linked);
  mainViewAfter(*direct, *scene, LinkSnapshot{}, 4);
  const Image truth = direct->readSlotImage(0);
  LinkSnapshot link = digital(8000);
  link.settings.frame_rate = 5;
  SimSnapshot snap = scene->snapshot;
  snap.link = link;
  for (int i = 0; i < 24; ++i) {
    snap.time = scene->snapshot.time + i / 30.0;
    linked->render(snap, HudState{});
    if (i < 12) continue;  // pictures have arrived by now
    SCOPED_TRACE(i);
    EXPECT_GT(psnr(truth, linked->readSlotImage(0)), 22.0);
  }
}

TEST(LinkedHud, TheSameSnapshotsGiveTheSameArtefactsBitForBit) {
  auto scene = test::testScene();
  auto a = makeRenderer(*scene), b = makeRenderer(*scene);
  ASSERT_TRUE(a && b);
  const Image first = mainViewAfter(*a, *scene, digital(600, 0.3));
  const Image second = mainViewAfter(*b, *scene, digital(600, 0.3));
  EXPECT_EQ(first.rgba, second.rgba);
  EXPECT_GT(a->videoLink()->stats(2).packets_lost + a->videoLink()->stats(2).frames_lost, 0u);
  const Image full = a->readFramebuffer();
  EXPECT_EQ(full.rgba, b->readFramebuffer().rgba) << "the slots and badges too";
}

TEST(LinkedHud, SingleFeedModeSendsOnlyTheMainViewsCamera) {
  auto scene = test::testScene();
  auto renderer = makeRenderer(*scene);
  ASSERT_TRUE(renderer);
  LinkSnapshot link = digital(2000);
  link.settings.single_feed = true;
  mainViewAfter(*renderer, *scene, link);
  const VideoLink& video = *renderer->videoLink();
  for (int feed = 0; feed < video.feeds(); ++feed) {
    SCOPED_TRACE(feed);
    if (feed == 2)
      EXPECT_GT(video.stats(feed).frames_sent, 20u);
    else
      EXPECT_EQ(video.stats(feed).frames_sent, 0u);
  }
  // the camera on the main view gets the whole budget: 2 Mbit/s at 25 frames a second
  EXPECT_GT(video.stats(2).last_frame_bytes, 4000u);
}

TEST(LinkedHud, AFailedCameraShowsNoSignalInItsSlot) {
  auto scene = test::testScene();
  auto renderer = makeRenderer(*scene);
  ASSERT_TRUE(renderer);
  LinkSnapshot link = digital(4000);
  mainViewAfter(*renderer, *scene, link, 20);
  const Rect slot = renderer->layout().slots[0];
  const Image before = renderer->readFramebuffer().crop(slot.x, slot.y, slot.w, slot.h);
  link.failed_cameras = 1u << 0;
  mainViewAfter(*renderer, *scene, link, 5);
  EXPECT_EQ(renderer->videoLink()->view(0).state, FeedState::NoSignal);
  EXPECT_EQ(renderer->videoLink()->view(1).state, FeedState::Live);
  // the slot keeps its last picture under the NO SIGNAL badge: the badge's dark box is new
  const Image after = renderer->readFramebuffer().crop(slot.x, slot.y, slot.w, slot.h);
  int darker = 0;
  for (size_t i = 0; i < after.rgba.size(); i += 4)
    darker += after.rgba[i] + 40 < before.rgba[i] && after.rgba[i + 1] + 40 < before.rgba[i + 1];
  EXPECT_GT(darker, 200);
}

}  // namespace
}  // namespace rcvsim
