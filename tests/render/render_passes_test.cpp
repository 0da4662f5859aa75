// The renderer as its parts: the scene extractor's draw lists (no GL), the passes a frame runs
// and their times, culling placement by placement, and the passes' readout on F3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/render/renderer.h"
#include "scene_extractor.h"
#include "scene_fixture.h"

namespace rcvsim {
namespace {

std::unique_ptr<Renderer> passRenderer(const Heightfield& terrain, RendererSettings settings,
                                       const SceneModel& model = {}) {
  settings.width = 640;
  settings.height = 360;
  Scenery scenery;
  scenery.model = model;
  auto r = Renderer::create(test::headlessContext(), settings, terrain, {}, scenery);
  EXPECT_TRUE(r.ok()) << r.describeErrors();
  return r ? std::move(r.value()) : nullptr;
}

std::vector<std::string> namesOf(const std::vector<PassTime>& passes) {
  std::vector<std::string> names;
  for (const PassTime& p : passes) names.push_back(p.name);
  return names;
}

ShapeInfo crate() {
  ShapeInfo box;
  box.kind = ShapeKind::Box;
  box.half_extents = {0.4, 0.4, 0.4};
  return box;
}

// the extractor is plain data: it makes no GL call and needs no context
TEST(SceneExtractor, MakesTheDrawListOfASnapshot) {
  test::TestScene scene;
  scene.add(BodyRole::Obstacle, crate(), {6.0, 1.0, 0.4}, 0.0);
  RopeSnapshot rope;
  rope.anchor_vehicle = {-2.0, 0.0, 0.6};
  rope.anchor_load = {-6.0, 0.0, 0.4};
  rope.length = 4.5;  // slack: it sags
  scene.snapshot.ropes.push_back(rope);
  scene.snapshot.vehicle.left_track_speed = 2.0;
  scene.snapshot.vehicle.right_track_speed = -1.0;
  const TrackedVehicleSettings vehicle;
  auto made = render::SceneExtractor::create({"", vehicle, scene.model, {-9.0f, 7.0f, 0.0f}});
  ASSERT_TRUE(made) << made.describeErrors();
  render::SceneExtractor& extractor = made.value();
  render::DrawList list;
  extractor.extract(scene.snapshot, list);
  // without models: the hull, two belts, a box per camera; the operator's three pieces; the
  // crate; the rope's 16 segments
  const size_t vehicle_boxes = 3 + vehicle.cameras.size();
  ASSERT_EQ(list.size(), vehicle_boxes + 3 + 1 + 16);
  const render::Placement& box = list[vehicle_boxes + 3];
  EXPECT_TRUE(box.scale.isApprox(Eigen::Vector3f(0.8f, 0.8f, 0.8f)));
  EXPECT_TRUE(box.translation.isApprox(Eigen::Vector3f(6.0f, 1.0f, 0.4f)));
  const float lowest_rope = std::min_element(list.end() - 16, list.end(), [](auto& a, auto& b) {
                              return a.translation.z() < b.translation.z();
                            })->translation.z();
  EXPECT_LT(lowest_rope, 0.2f);  // a slack rope hangs below both its ends
  // the belts run on by the time between snapshots, each its own way
  const float left_before = list[1].belt_offset, right_before = list[2].belt_offset;
  scene.snapshot.time += 0.1;
  extractor.extract(scene.snapshot, list);
  EXPECT_NEAR(list[1].belt_offset - left_before, -0.2f, 1e-5f);
  EXPECT_NEAR(list[2].belt_offset - right_before, 0.1f, 1e-5f);
  EXPECT_DOUBLE_EQ(extractor.time(), scene.snapshot.time);
}

TEST(RenderPasses, AFrameRunsItsPassesInOrderAndTimesEach) {
  const Heightfield terrain = test::testTerrain();
  auto renderer = passRenderer(terrain, {});
  ASSERT_TRUE(renderer);
  test::TestScene scene;
  FrameStats frame;
  for (int i = 0; i < 6; ++i) frame = renderer->render(scene.snapshot, HudState{});
  EXPECT_EQ(namesOf(frame.pass_times),
            (std::vector<std::string>{"scene", "slots", "main view", "cameras", "overlay"}));
  double passes_ms = 0;
  for (const PassTime& p : frame.pass_times) {
    EXPECT_GE(p.cpu_ms, 0.0) << p.name;
    passes_ms += p.cpu_ms;
    // llvmpipe rasterises every pass of a tile together: its queries are not per pass
    EXPECT_TRUE(std::isnan(p.gpu_ms)) << p.name;
  }
  EXPECT_LE(passes_ms, frame.submit_ms + 0.05);
}

// each pass finished before the next: the main view's time then holds its rasterisation, far
// more than submitting it does
TEST(RenderPasses, SerialTimingHoldsEachPassToItsEnd) {
  const Heightfield terrain = test::testTerrain();
  RendererSettings serial;
  serial.serial_pass_timing = true;
  auto a = passRenderer(terrain, {}), b = passRenderer(terrain, serial);
  ASSERT_TRUE(a && b);
  test::TestScene scene;
  auto main_ms = [&](Renderer& r) {
    std::vector<double> ms;
    for (int i = 0; i < 7; ++i) {
      const FrameStats frame = r.render(scene.snapshot, HudState{});
      r.finish();
      for (const PassTime& p : frame.pass_times)
        if (p.name == "main view") ms.push_back(p.cpu_ms);
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
  };
  EXPECT_GT(main_ms(*b), 1.5 * main_ms(*a));
}

// a view draws what its frustum holds, placement by placement: a crate behind the front camera
// costs it nothing, in the same ground cell as one in front of it that it draws
TEST(RenderPasses, AViewCullsEachPlacementByItsOwnBounds) {
  const Heightfield terrain = test::testTerrain();
  test::TestScene ahead, behind, none;
  const double z = terrain.heightAt(0, 0);
  for (test::TestScene* s : {&ahead, &behind, &none})
    s->snapshot.vehicle.chassis.position = {0, 0, z};
  ahead.add(BodyRole::Obstacle, crate(), {4.0, 0.0, z + 0.4}, 0.0);
  behind.add(BodyRole::Obstacle, crate(), {-4.0, 0.0, z + 0.4}, 0.0);
  none.addShape(crate());
  auto renderer = passRenderer(terrain, {}, ahead.model);
  ASSERT_TRUE(renderer);
  auto mainTriangles = [&](const SimSnapshot& snap) {
    renderer->render(snap, HudState{});
    return renderer->render(snap, HudState{}).views.front().triangles;
  };
  const int64_t bare = mainTriangles(none.snapshot);
  EXPECT_EQ(mainTriangles(ahead.snapshot), bare + 12);
  EXPECT_EQ(mainTriangles(behind.snapshot), bare);
}

// a hull small on a view's screen is drawn as its box, and one under a quarter of a pixel in
// radius not at all; near, its own faces
TEST(RenderPasses, APieceSmallOnScreenStandsInAsItsBox) {
  const Heightfield terrain = test::testTerrain();
  const double z = terrain.heightAt(0, 0);
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0, 0, z};
  auto stone = [](double size) {  // ten points around a sphere of `size`
    ShapeInfo hull;
    hull.kind = ShapeKind::ConvexHull;
    for (int i = 0; i < 10; ++i) {
      const double u = i * 2.399963, v = std::acos(1.0 - 2.0 * (i + 0.5) / 10);
      hull.hull_points.push_back(
          size * Vec3(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), std::cos(v)));
    }
    return hull;
  };
  const ShapeId stone_id = scene.addShape(stone(0.2)), grain_id = scene.addShape(stone(0.01));
  auto renderer = passRenderer(terrain, {}, scene.model);
  ASSERT_TRUE(renderer);
  auto mainTriangles = [&](std::optional<ShapeId> shape, double x) {
    SimSnapshot snap = scene.snapshot;
    if (shape) {
      test::TestScene with = scene;
      with.place(BodyRole::Debris, *shape, {x, 0.0, z + 1.2}, 0.0);
      snap = with.snapshot;
    }
    renderer->render(snap, HudState{});
    return renderer->render(snap, HudState{}).views.front().triangles;
  };
  const int64_t bare = mainTriangles(std::nullopt, 0.0);
  std::vector<Eigen::Vector3f> points;
  for (const Vec3& q : scene.model.shape(stone_id).hull_points) points.push_back(q.cast<float>());
  const int64_t faces = int64_t(render::makeConvexHull(points).indices.size() / 3);
  ASSERT_GT(faces, 12);
  EXPECT_EQ(mainTriangles(stone_id, 4.0), bare + faces);
  EXPECT_EQ(mainTriangles(stone_id, 40.0), bare + 12);
  EXPECT_EQ(mainTriangles(grain_id, 40.0), bare);
}

// F3 shows the frame time, and a line of every pass's time above the readout
TEST(RenderPasses, TheFrameTimeReadoutListsThePasses) {
  const HudLayout layout = layoutHud(1280, 720, 256, 144, 5);
  const std::vector<std::string> names = {"a", "b", "c", "d", "e", "third_person", "operator"};
  HudReadout readout;
  readout.passes = {{"scene", 0.4, std::nan("")}, {"slots", 0.1, 0.2},    {"main view", 3.1, 5.2},
                    {"cameras", 1.9, 2.0},        {"overlay", 12.2, 1.0}, {"ui", 0.3, 0.4},
                    {"present", 25.1, 3.0}};
  HudState shown;
  shown.show_frame_time = true;
  HudState hidden;
  HudReadout no_passes = readout;
  no_passes.passes.clear();
  const auto with = buildHudOverlay(layout, shown, names, readout);
  const auto without = buildHudOverlay(layout, shown, names, no_passes);
  EXPECT_GT(with.size(), without.size() + 20);  // a panel and its letters
  const float readout_top = float(720 - readoutPanelHeight(layout));
  // above the readout, clear of the third person's window in the corner
  const Rect& third = layout.slots[size_t(thirdPersonView(5))];
  for (size_t i = without.size(); i < with.size(); ++i) {
    EXPECT_LT(with[i].y1, readout_top);
    EXPECT_GT(with[i].x0, float(third.x + third.w));
  }
  // without F3 the passes are not shown
  EXPECT_EQ(buildHudOverlay(layout, hidden, names, readout).size(),
            buildHudOverlay(layout, hidden, names, no_passes).size());
  // the editor's view: no windows and no readout, so nothing of the HUD at all
  HudState editor;
  editor.slot_mask = 0;
  editor.readout = false;
  EXPECT_TRUE(buildHudOverlay(layout, editor, names, readout).empty());
  editor.readout = true;
  EXPECT_FALSE(buildHudOverlay(layout, editor, names, readout).empty());
}

}  // namespace
}  // namespace rcvsim
