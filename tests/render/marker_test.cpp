// Objective markers in the world: zone rings and beacons, target chevrons, in every view that
// sees them and in their state's colour. Headless on llvmpipe through EGL.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "rcvsim/hud/hud.h"
#include "rcvsim/render/renderer.h"
#include "scene_fixture.h"
#include "view.h"

namespace rcvsim {
namespace {

constexpr int kWidth = 640, kHeight = 360;

std::unique_ptr<Renderer> makeRenderer(const Heightfield& terrain, const SceneModel& model = {}) {
  RendererSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  Scenery scenery;
  scenery.model = model;
  auto r = Renderer::create(test::headlessContext(), settings, terrain, {}, scenery);
  EXPECT_TRUE(r.ok()) << r.describeErrors();
  return r ? std::move(r.value()) : nullptr;
}

// The front camera full screen with no camera windows over it: the whole frame is its image.
Image frontView(Renderer& renderer, const SimSnapshot& snapshot) {
  HudState hud;
  hud.slot_mask = 0;
  for (int i = 0; i < 2; ++i) renderer.render(snapshot, hud);
  return renderer.readFramebuffer();
}

// What `view`'s small window shows, with the third-person view full screen (the windows lag a
// frame).
Image slotView(Renderer& renderer, const SimSnapshot& snapshot, int view) {
  HudState hud;
  hud.active_view = thirdPersonView(5);
  for (int i = 0; i < 2; ++i) renderer.render(snapshot, hud);
  return renderer.readSlotImage(view);
}

// Where a world point lands in the full-screen front camera (px, top-left origin), the camera
// built as the renderer builds it.
Eigen::Vector2f projectFront(const Pose& chassis, const Vec3& world) {
  const CameraMount m = TrackedVehicleSettings{}.cameras[2];
  const Quat q = chassis.orientation *
                 Quat(Eigen::AngleAxisd(-m.yaw_deg * M_PI / 180.0, Vec3::UnitZ())) *
                 Quat(Eigen::AngleAxisd(-m.pitch_deg * M_PI / 180.0, Vec3::UnitY()));
  const auto camera =
      render::ViewCamera::look(chassis.transformPoint(m.position).cast<float>(),
                               (q * Vec3::UnitX()).cast<float>(), (q * Vec3::UnitZ()).cast<float>(),
                               float(m.fov_deg), float(kWidth) / kHeight, 0.25f, 400.0f, kHeight);
  const Eigen::Vector4f clip = camera.view_proj * world.cast<float>().homogeneous();
  return {(0.5f + 0.5f * clip.x() / clip.w()) * kWidth,
          (0.5f - 0.5f * clip.y() / clip.w()) * kHeight};
}

// How two images differ: the pixels that changed, and the summed change of each channel over
// them (which colour was laid over the scene).
struct Change {
  int pixels = 0;
  double red = 0, green = 0, blue = 0;
  int whites = 0;  // changed pixels that are now near white
};

Change compare(const Image& before, const Image& after) {
  Change c;
  if (before.width != after.width || before.height != after.height) return {-1};
  for (int y = 0; y < after.height; ++y)
    for (int x = 0; x < after.width; ++x) {
      const uint8_t *a = before.at(x, y), *b = after.at(x, y);
      const int dr = b[0] - a[0], dg = b[1] - a[1], db = b[2] - a[2];
      if (std::max({std::abs(dr), std::abs(dg), std::abs(db)}) <= 6) continue;
      ++c.pixels;
      c.red += dr, c.green += dg, c.blue += db;
      if (b[0] > 200 && b[1] > 200 && b[2] > 200) ++c.whites;
    }
  return c;
}

Image around(const Image& image, const Eigen::Vector2f& at, int half) {
  return image.crop(int(at.x()) - half, int(at.y()) - half, 2 * half, 2 * half);
}

void writeShot(const char* name, const Image& image) {
  if (std::getenv("RCVSIM_RENDER_SHOTS"))
    (void)writePng((std::filesystem::temp_directory_path() / name).string(), image);
}

// The vehicle at the origin facing north (+y), where the test ground rises gently, so the
// front camera sees the ground out to the far plane.
struct MarkerScene {
  Heightfield terrain = test::testTerrain();
  test::TestScene scene;
  MarkerScene() {
    scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
    scene.snapshot.vehicle.chassis.orientation = yawRotation(M_PI / 2);
  }
  Vec3 ground(double x, double y, double above = 0.0) const {
    return {x, y, terrain.heightAt(x, y) + above};
  }
  const Pose& chassis() const { return scene.snapshot.vehicle.chassis; }
};

// An objective with a round zone at (x, y).
ObjectiveSnapshot zoneObjective(double x, double y, double radius, ObjectiveState state) {
  ObjectiveSnapshot o;
  o.description = "Reach the zone";
  o.state = state;
  ZoneSnapshot zone;
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * M_PI * i / 48;
    zone.outline.push_back({x + radius * std::cos(a), y + radius * std::sin(a)});
  }
  zone.anchor = {x, y};
  o.zone = zone;
  return o;
}

TEST(Markers, ZoneAheadShowsInTheFrontViewAndItsWindow) {
  MarkerScene m;
  auto renderer = makeRenderer(m.terrain);
  ASSERT_TRUE(renderer);
  SimSnapshot& snap = m.scene.snapshot;
  ObjectiveSnapshot objective = zoneObjective(0.0, 10.0, 2.5, ObjectiveState::Current);
  const ObjectiveSnapshot zone = objective;
  objective.zone.reset();  // the same objective with nowhere to point
  snap.objectives = {objective};
  const Image plain = frontView(*renderer, snap), plain_slot = slotView(*renderer, snap, 2);
  snap.objectives = {zone};
  const Image shown = frontView(*renderer, snap), shown_slot = slotView(*renderer, snap, 2);
  writeShot("rcvsim_markers_zone.png", shown);

  // the ring's near side on the ground, and the beacon standing over the zone's middle
  const Eigen::Vector2f ring = projectFront(m.chassis(), m.ground(0.0, 7.5));
  const Eigen::Vector2f beacon = projectFront(m.chassis(), m.ground(0.0, 10.0, 3.0));
  ASSERT_GT(ring.y(), 0);
  ASSERT_LT(ring.y(), kHeight);
  ASSERT_GT(beacon.y(), 0);
  EXPECT_GT(compare(around(plain, ring, 8), around(shown, ring, 8)).pixels, 20);
  EXPECT_GT(compare(around(plain, beacon, 4), around(shown, beacon, 4)).pixels, 20);
  // the ground between the vehicle and the zone is untouched
  const Eigen::Vector2f near = projectFront(m.chassis(), m.ground(0.0, 5.0));
  EXPECT_EQ(compare(around(plain, near, 10), around(shown, near, 10)).pixels, 0);
  // the small window of the same camera shows it too
  EXPECT_GT(compare(plain_slot, shown_slot).pixels, 20);
}

TEST(Markers, ZoneBehindLeavesTheFrontViewAlone) {
  MarkerScene m;
  auto renderer = makeRenderer(m.terrain);
  ASSERT_TRUE(renderer);
  SimSnapshot& snap = m.scene.snapshot;
  ObjectiveSnapshot objective = zoneObjective(-7.0, -7.0, 2.5, ObjectiveState::Current);
  const ObjectiveSnapshot zone = objective;
  objective.zone.reset();
  snap.objectives = {objective};
  const Image plain = frontView(*renderer, snap), plain_rear = slotView(*renderer, snap, 0);
  snap.objectives = {zone};
  const Image shown = frontView(*renderer, snap), shown_rear = slotView(*renderer, snap, 0);
  EXPECT_EQ(compare(plain, shown).pixels, 0);
  // it is drawn: the rear-left camera, which faces it, sees it
  EXPECT_GT(compare(plain_rear, shown_rear).pixels, 20);
}

// The summed colour change where a zone ahead in `state` is drawn.
Change zoneChange(ObjectiveState state, bool no_go) {
  MarkerScene m;
  auto renderer = makeRenderer(m.terrain);
  if (!renderer) return {-1};
  SimSnapshot& snap = m.scene.snapshot;
  ObjectiveSnapshot objective = zoneObjective(0.0, 10.0, 2.5, state);
  objective.zone->no_go = no_go;
  const ObjectiveSnapshot zone = objective;
  objective.zone.reset();
  snap.objectives = {objective};
  const Image plain = frontView(*renderer, snap);
  snap.objectives = {zone};
  const Image shown = frontView(*renderer, snap);
  if (no_go) writeShot("rcvsim_markers_no_go.png", shown);
  return compare(plain, shown);
}

TEST(Markers, TheStateColourShows) {
  const Change done = zoneChange(ObjectiveState::Done, false);
  ASSERT_GT(done.pixels, 100);
  EXPECT_GT(done.green, done.red);
  EXPECT_GT(done.green, done.blue);
  const Change failed = zoneChange(ObjectiveState::Failed, false);
  ASSERT_GT(failed.pixels, 100);
  EXPECT_GT(failed.red, failed.green);
  EXPECT_GT(failed.red, failed.blue);
  EXPECT_EQ(failed.whites, 0);
  const Change current = zoneChange(ObjectiveState::Current, false);  // amber
  ASSERT_GT(current.pixels, 100);
  EXPECT_GT(current.red, current.blue);
  EXPECT_GT(current.green, current.blue);
  const Change pending = zoneChange(ObjectiveState::Pending, false);  // grey-white
  ASSERT_GT(pending.pixels, 100);
  EXPECT_GT(pending.blue, done.blue);
  EXPECT_GT(pending.blue, failed.blue);
}

TEST(Markers, NoGoZoneIsRedAndStripedWhateverItsState) {
  const Change no_go = zoneChange(ObjectiveState::Done, true);
  ASSERT_GT(no_go.pixels, 100);
  EXPECT_GT(no_go.red, no_go.green);
  EXPECT_GT(no_go.red, no_go.blue);
  EXPECT_GT(no_go.whites, 10);  // the white stripes of its ribbon
}

TEST(Markers, BeaconShowsThroughAWallThatHidesTheRing) {
  MarkerScene m;
  ShapeInfo wall;
  wall.kind = ShapeKind::Box;
  wall.half_extents = {5.0, 0.2, 3.0};
  m.scene.add(BodyRole::Obstacle, wall, m.ground(0.0, 6.0, 2.9), 0.0);
  auto renderer = makeRenderer(m.terrain, m.scene.model);
  ASSERT_TRUE(renderer);
  SimSnapshot& snap = m.scene.snapshot;
  ObjectiveSnapshot objective = zoneObjective(0.0, 12.0, 2.0, ObjectiveState::Current);
  const ObjectiveSnapshot zone = objective;
  objective.zone.reset();
  snap.objectives = {objective};
  const Image plain = frontView(*renderer, snap);
  snap.objectives = {zone};
  const Image shown = frontView(*renderer, snap);
  writeShot("rcvsim_markers_wall.png", shown);
  const Eigen::Vector2f ring = projectFront(m.chassis(), m.ground(2.0, 12.0));
  const Eigen::Vector2f beacon = projectFront(m.chassis(), m.ground(0.0, 12.0, 3.0));
  EXPECT_EQ(compare(around(plain, ring, 6), around(shown, ring, 6)).pixels, 0);
  const Change through = compare(around(plain, beacon, 4), around(shown, beacon, 4));
  EXPECT_GT(through.pixels, 10);
}

TEST(Markers, ChevronFloatsAboveTheTargetOfAnOpenGoal) {
  MarkerScene m;
  ShapeInfo box;
  box.kind = ShapeKind::Box;
  box.half_extents = {0.5, 0.5, 0.5};
  const Vec3 prop = m.ground(1.5, 10.0, 0.5);
  m.scene.add(BodyRole::Prop, box, prop, 0.0);
  auto renderer = makeRenderer(m.terrain, m.scene.model);
  ASSERT_TRUE(renderer);
  SimSnapshot& snap = m.scene.snapshot;
  ObjectiveSnapshot tow;
  tow.description = "Tow the crate";
  tow.state = ObjectiveState::Current;
  snap.objectives = {tow};
  const Image plain = frontView(*renderer, snap);
  snap.objectives[0].target = PropId{0};
  snap.objectives[0].target_position = prop;
  const Image marked = frontView(*renderer, snap);
  writeShot("rcvsim_markers_target.png", marked);
  const Eigen::Vector2f above = projectFront(m.chassis(), prop + Vec3(0, 0, 2.5));
  const Eigen::Vector2f on = projectFront(m.chassis(), prop);
  ASSERT_GT(above.y(), 4);
  const Change chevron = compare(around(plain, above, 5), around(marked, above, 5));
  EXPECT_GT(chevron.pixels, 30);
  EXPECT_GT(chevron.red, chevron.blue);  // amber: the current goal
  EXPECT_EQ(compare(around(plain, on, 8), around(marked, on, 8)).pixels, 0);
  // a met goal no longer points at its prop
  snap.objectives[0].state = ObjectiveState::Done;
  EXPECT_EQ(compare(plain, frontView(*renderer, snap)).pixels, 0);
}

TEST(Markers, LimitWithoutAZoneDrawsNothing) {
  MarkerScene m;
  auto renderer = makeRenderer(m.terrain);
  ASSERT_TRUE(renderer);
  SimSnapshot& snap = m.scene.snapshot;
  const Image bare = slotView(*renderer, snap, 2);
  ObjectiveSnapshot limit;
  limit.description = "Stay below 1.2 m/s";
  limit.limit = true;
  limit.state = ObjectiveState::Failed;
  snap.objectives = {limit};
  EXPECT_EQ(compare(bare, slotView(*renderer, snap, 2)).pixels, 0);
}

}  // namespace
}  // namespace rcvsim
