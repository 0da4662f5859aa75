// Renderer and HUD tests; all run headless on llvmpipe through EGL.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "rcvsim/core/log.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/hud/objective_colours.h"
#include "rcvsim/render/model.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/render/ui_layer.h"
#include "scene_fixture.h"
#include "view.h"

namespace rcvsim {
namespace {

constexpr int kWidth = 640, kHeight = 360;

std::unique_ptr<Renderer> makeRenderer(const Heightfield& terrain,
                                       const TrackedVehicleSettings& vehicle = {},
                                       RendererSettings settings = {},
                                       const SceneModel& model = {}) {
  settings.width = settings.width == 1280 ? kWidth : settings.width;
  settings.height = settings.height == 720 ? kHeight : settings.height;
  Scenery scenery;
  scenery.model = model;
  auto r = Renderer::create(test::headlessContext(), settings, terrain, vehicle, scenery);
  EXPECT_TRUE(r.ok()) << r.describeErrors();
  return r ? std::move(r.value()) : nullptr;
}

// Mean absolute difference per channel between two equally sized images.
double meanDifference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return 255.0;
  double sum = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
  return sum / double(a.rgba.size());
}

// Box-filters `image` down by an integer factor.
Image shrink(const Image& image, int factor) {
  Image out{image.width / factor, image.height / factor, {}};
  out.rgba.resize(size_t(out.width) * out.height * 4);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy)
          for (int dx = 0; dx < factor; ++dx) sum += image.at(x * factor + dx, y * factor + dy)[c];
        out.at(x, y)[c] = uint8_t(sum / (factor * factor));
      }
  return out;
}

// The part of a slot the view's image shows: inside the 2-px frame, above the label strip.
Image slotPicture(const Image& image, const Rect& r) {
  return image.crop(r.x + 2, r.y + 2, r.w - 4, r.h - 4 - kSlotLabelHeight);
}

uint32_t pixel(const Image& image, int x, int y) {
  const uint8_t* p = image.at(x, y);
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

TEST(Hud, CycleWrapsBothWays) {
  EXPECT_EQ(cycleView(6, 1, 7), 0);
  EXPECT_EQ(cycleView(0, -1, 7), 6);
  EXPECT_EQ(cycleView(2, 0, 7), 2);
  HudState s;
  applyHudButtons(s, kButtonNextCamera | kButtonToggleStats, 7);
  EXPECT_EQ(s.active_view, 3);
  EXPECT_TRUE(s.show_frame_time);
}

TEST(Hud, LayoutPutsCamerasOnTopAndThirdPersonBottomLeft) {
  const HudLayout l = layoutHud(1280, 720, 256, 144, 5);
  ASSERT_EQ(l.slots.size(), 7u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(l.slots[i].y, 0);
    EXPECT_EQ(l.slots[i].x, 256 * i);
  }
  EXPECT_EQ(l.slots[thirdPersonView(5)].x, 0);
  EXPECT_EQ(l.slots[thirdPersonView(5)].y, 720 - 144);
  EXPECT_EQ(setupSlotMask("1", 5), 0b100u);
  EXPECT_EQ(setupSlotMask("3", 5), 0b1110u);
  EXPECT_EQ(setupSlotMask("5+third", 5), 0b111111u);
  EXPECT_EQ(setupSlotMask("7", 5), 0u);
}

TEST(Headless, ContextIsGl45CoreOnAnyDriver) {
  const std::string name = test::headlessContext().rendererName();
  EXPECT_FALSE(name.empty());
  EXPECT_FALSE(test::headlessContext().hasWindow());
}

TEST(HudFrame, SlotsShowTheirCamerasAndTheActivePassIsSkipped) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, {}, scene->model);
  ASSERT_TRUE(renderer);
  HudState hud;  // front active, 5 cameras + third person in slots
  FrameStats stats;
  for (int i = 0; i < 2; ++i) stats = renderer->render(scene->snapshot, hud);
  const Image frame = renderer->readFramebuffer();
  ASSERT_EQ(frame.width, kWidth);
  ASSERT_EQ(frame.height, kHeight);

  // the front camera fills the screen, so its small pass is not rendered at all
  EXPECT_EQ(stats.passes, 6);
  ASSERT_EQ(stats.views.size(), 6u);
  EXPECT_TRUE(stats.views[0].main);
  EXPECT_EQ(stats.views[0].view, 2);
  for (size_t i = 1; i < stats.views.size(); ++i) {
    EXPECT_NE(stats.views[i].view, 2);
    EXPECT_FALSE(stats.views[i].main);
    EXPECT_GT(stats.views[i].triangles, 0);
  }

  const HudLayout& layout = renderer->layout();
  std::vector<Image> pictures;
  for (int v : {0, 1, 3, 4, thirdPersonView(5)}) {
    const Image shown = slotPicture(frame, layout.slots[v]);
    const Image own =
        slotPicture(renderer->readSlotImage(v), {0, 0, layout.slots[v].w, layout.slots[v].h});
    EXPECT_EQ(meanDifference(shown, own), 0.0) << "slot of view " << v;
    for (const Image& other : pictures)
      EXPECT_GT(meanDifference(shown, other), 3.0) << "slot of view " << v << " repeats another";
    pictures.push_back(shown);
  }

  // the active slot carries the marker border, the others do not
  const Rect& active = layout.slots[2];
  EXPECT_EQ(pixel(frame, active.x + active.w / 2, active.y), kActiveSlotBorder);
  for (int v : {0, 1, 3, 4})
    EXPECT_NE(pixel(frame, layout.slots[v].x + layout.slots[v].w / 2, layout.slots[v].y),
              kActiveSlotBorder);
}

TEST(HudFrame, SetupsRenderOnePassPerVisibleView) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, {}, scene->model);
  ASSERT_TRUE(renderer);
  for (const auto& [setup, passes] :
       {std::pair{"1", 1}, std::pair{"3", 3}, std::pair{"5", 5}, std::pair{"5+third", 6}}) {
    HudState hud;
    hud.slot_mask = setupSlotMask(setup, 5);
    EXPECT_EQ(renderer->render(scene->snapshot, hud).passes, passes) << setup;
  }
}

TEST(HudFrame, ReadBackSmallerAndTogetherTheFramesAreTheSamePictures) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, {}, scene->model);
  ASSERT_TRUE(renderer);
  HudState hud;
  for (int i = 0; i < 2; ++i) renderer->render(scene->snapshot, hud);
  // a station's view of the frame: half as wide, and like the whole one shrunk
  const Image whole = renderer->readFramebuffer();
  const Image half = renderer->readFramebuffer(whole.width / 2);
  ASSERT_EQ(half.width, whole.width / 2);
  ASSERT_EQ(half.height, whole.height / 2);
  EXPECT_EQ(renderer->readFramebuffer(whole.width * 2).width, whole.width) << "never larger";
  const Image shrunk = shrink(whole, 2);
  double difference = 0;
  for (size_t i = 0; i < half.rgba.size(); ++i)
    difference += std::abs(int(half.rgba[i]) - int(shrunk.rgba[i]));
  EXPECT_LT(difference / double(half.rgba.size()), 6.0) << "mean difference per channel";
  // the windows read together are the windows read one by one
  const std::vector<int> views = {0, 1, 2, 3, 4};
  const std::vector<Image> together = renderer->readSlotImages(views);
  ASSERT_EQ(together.size(), views.size());
  for (int v : views) EXPECT_EQ(together[size_t(v)].rgba, renderer->readSlotImage(v).rgba) << v;
}

TEST(HudFrame, CyclingChangesTheFullScreenViewAndTheMarkedSlot) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, {}, scene->model);
  ASSERT_TRUE(renderer);
  HudState hud;
  for (int i = 0; i < 2; ++i) renderer->render(scene->snapshot, hud);
  std::vector<Image> small;  // every camera's image, taken while the front one was active
  for (int v = 0; v < 5; ++v) small.push_back(renderer->readSlotImage(v));

  applyHudButtons(hud, kButtonNextCamera, viewCount(5));
  ASSERT_EQ(hud.active_view, 3);
  FrameStats stats;
  for (int i = 0; i < 2; ++i) stats = renderer->render(scene->snapshot, hud);
  EXPECT_EQ(stats.views[0].view, 3);
  const Image frame = renderer->readFramebuffer();
  const HudLayout& layout = renderer->layout();

  // the full screen, shrunk to slot size, looks like the front-right camera's small image
  const Image screen = shrink(frame, 5);
  const Rect middle{0, screen.height / 4, screen.width, screen.height / 2};  // below the slot row
  auto band = [&](const Image& i) { return i.crop(middle.x, middle.y, middle.w, middle.h); };
  const double to_front_right = meanDifference(band(screen), band(small[3]));
  for (int v : {0, 1, 4})
    EXPECT_LT(to_front_right, meanDifference(band(screen), band(small[v]))) << "view " << v;

  EXPECT_EQ(pixel(frame, layout.slots[3].x + 10, layout.slots[3].y), kActiveSlotBorder);
  EXPECT_NE(pixel(frame, layout.slots[2].x + 10, layout.slots[2].y), kActiveSlotBorder);
  // the front camera's slot is live again
  EXPECT_EQ(meanDifference(slotPicture(frame, layout.slots[2]),
                           slotPicture(renderer->readSlotImage(2),
                                       {0, 0, layout.slots[2].w, layout.slots[2].h})),
            0.0);
}

TEST(HudFrame, StatsCountDrawCallsAndTriangles) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, {}, scene->model);
  ASSERT_TRUE(renderer);
  const FrameStats stats = renderer->render(scene->snapshot, HudState{});
  int64_t triangles = 0;
  for (const ViewStats& v : stats.views) {
    EXPECT_GT(v.draw_calls, 0);
    EXPECT_GE(v.submit_ms, 0.0);
    triangles += v.triangles;
  }
  EXPECT_GT(stats.triangles, triangles);  // the HUD's own quads come on top
  EXPECT_GT(stats.draw_calls, stats.passes);
}

TEST(Screenshot, WritesAndReadsBackAPng) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, {}, scene->model);
  ASSERT_TRUE(renderer);
  renderer->render(scene->snapshot, HudState{});
  const Image frame = renderer->readFramebuffer();
  const std::string path = (std::filesystem::temp_directory_path() / "rcvsim_shot.png").string();
  ASSERT_TRUE(writePng(path, frame).ok());
  auto back = readPng(path);
  ASSERT_TRUE(back.ok()) << back.describeErrors();
  EXPECT_EQ(psnr(frame, back.value()), std::numeric_limits<double>::infinity());
  const Status bad = writePng("/nonexistent-dir/x.png", frame);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.describeErrors().find("/nonexistent-dir/x.png"), std::string::npos);
}

// ---- assets ----

std::filesystem::path scratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("rcvsim_render_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Assets, MissingModelIsAnErrorNamingTheFile) {
  const auto path = scratchDir("missing") / "vehicle.gltf";
  auto model = loadModel(path.string());
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.describeErrors().find(path.string()), std::string::npos)
      << model.describeErrors();

  RendererSettings settings;
  settings.assets_dir = path.parent_path().string();
  const Heightfield terrain = test::testTerrain();
  auto renderer = Renderer::create(test::headlessContext(), settings, terrain, {});
  ASSERT_FALSE(renderer.ok());
  EXPECT_NE(renderer.describeErrors().find("vehicle.gltf"), std::string::npos);
}

TEST(Assets, TruncatedModelIsAnErrorNamingTheFile) {
  const auto path = scratchDir("truncated") / "crate.gltf";
  std::ofstream(path) << R"({"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attri)";
  auto model = loadModel(path.string());
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.describeErrors().find(path.string()), std::string::npos)
      << model.describeErrors();
}

TEST(Assets, ShippedModelsLoadWhenPresent) {
  const std::filesystem::path dir = std::filesystem::path(RCVSIM_SOURCE_DIR) / "assets/models";
  if (!std::filesystem::exists(dir / "vehicle.gltf")) GTEST_SKIP() << "no assets/models yet";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".gltf") continue;
    auto model = loadModel(entry.path().string());
    EXPECT_TRUE(model.ok()) << model.describeErrors();
  }
  RendererSettings settings;
  settings.assets_dir = dir.string();
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, settings, scene->model);
  ASSERT_TRUE(renderer);
  HudState hud;
  hud.active_view = thirdPersonView(5);
  EXPECT_GT(renderer->render(scene->snapshot, hud).triangles, 0);
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

// ---- golden image ----
// Regenerate with: RCVSIM_UPDATE_GOLDEN=1 build/tests/render/rcvsim_render_tests
// --gtest_filter='Golden.*'

constexpr double kGoldenPsnr = 38.0;  // dB: a re-render scores ~54, a 2-degree turn ~30

Image renderGolden(const TrackedVehicleSettings& vehicle, const RendererSettings& settings,
                   const test::TestScene& scene, Scenery scenery = {}) {
  const Heightfield terrain = test::testTerrain();
  scenery.model = scene.model;
  auto r = Renderer::create(test::headlessContext(), settings, terrain, vehicle, scenery);
  EXPECT_TRUE(r.ok()) << r.describeErrors();
  if (!r) return {};
  for (int i = 0; i < 2; ++i) r.value()->render(scene.snapshot, HudState{});  // slots lag a frame
  return r.value()->readFramebuffer();
}

RendererSettings goldenSettings() {
  RendererSettings s;
  s.width = 320;
  s.height = 180;
  return s;
}

Image readGolden(const std::string& name) {
  auto loaded = readPng(std::string(RCVSIM_GOLDEN_DIR) + "/" + name);
  EXPECT_TRUE(loaded.ok()) << loaded.describeErrors()
                           << "(regenerate: RCVSIM_UPDATE_GOLDEN=1 rcvsim_render_tests)";
  return loaded ? loaded.value() : Image{};
}

const Image& golden() {
  static const Image image = readGolden("hud_320x180.png");
  return image;
}

// Compares a frame with its golden image, or rewrites the image under RCVSIM_UPDATE_GOLDEN.
void expectGolden(const Image& frame, const std::string& name) {
  const std::string path = std::string(RCVSIM_GOLDEN_DIR) + "/" + name;
  if (std::getenv("RCVSIM_UPDATE_GOLDEN")) {
    ASSERT_TRUE(writePng(path, frame).ok());
    GTEST_SKIP() << "rewrote " << path;
  }
  const double db = psnr(frame, readGolden(name));
  EXPECT_GE(db, kGoldenPsnr) << "write the frame with RCVSIM_UPDATE_GOLDEN=1 to inspect it";
}

TEST(Golden, FixedSceneMatchesTheCheckedInImage) {
  auto scene = test::testScene();
  expectGolden(renderGolden({}, goldenSettings(), *scene), "hud_320x180.png");
}

TEST(Golden, TurnedCameraFailsTheComparison) {
  if (std::getenv("RCVSIM_UPDATE_GOLDEN")) GTEST_SKIP();
  auto scene = test::testScene();
  TrackedVehicleSettings turned;
  turned.cameras[2].yaw_deg += 2.0;  // the front camera fills the screen
  EXPECT_LT(psnr(renderGolden(turned, goldenSettings(), *scene), golden()), kGoldenPsnr);
  TrackedVehicleSettings tilted;
  tilted.cameras[2].pitch_deg -= 2.0;
  EXPECT_LT(psnr(renderGolden(tilted, goldenSettings(), *scene), golden()), kGoldenPsnr);
}

TEST(Golden, MovedVehicleFailsTheComparison) {
  if (std::getenv("RCVSIM_UPDATE_GOLDEN")) GTEST_SKIP();
  auto scene = test::testScene();
  scene->snapshot.vehicle.chassis.position.x() += 0.3;
  EXPECT_LT(psnr(renderGolden({}, goldenSettings(), *scene), golden()), kGoldenPsnr);
}

TEST(Golden, ChangedLightingFailsTheComparison) {
  if (std::getenv("RCVSIM_UPDATE_GOLDEN")) GTEST_SKIP();
  auto scene = test::testScene();
  RendererSettings settings = goldenSettings();
  settings.light.sun_direction = {-0.45, 0.35, 0.82};
  EXPECT_LT(psnr(renderGolden({}, settings, *scene), golden()), kGoldenPsnr);
}

// ---- window ----

TEST(WindowContext, OpensRendersAndClosesUnderX) {
  if (!std::getenv("DISPLAY"))
    GTEST_SKIP() << "no DISPLAY; CTest runs this test again under xvfb-run (render_window_xvfb)";
  auto window = createWindowContext("rcvsim window test", 320, 180, false);
  ASSERT_TRUE(window.ok()) << window.describeErrors();
  EXPECT_TRUE(window.value()->hasWindow());
  int w = 0, h = 0;
  window.value()->drawableSize(w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 180);
  {
    const Heightfield terrain = test::testTerrain();
    auto scene = test::testScene();
    Scenery scenery;
    scenery.model = scene->model;
    auto renderer = Renderer::create(*window.value(), goldenSettings(), terrain, {}, scenery);
    ASSERT_TRUE(renderer.ok()) << renderer.describeErrors();
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(renderer.value()->render(scene->snapshot, HudState{}).passes, 6);
    renderer.value()->finish();
  }  // the renderer goes before its context
  window.value().reset();
}

}  // namespace
}  // namespace rcvsim

// ---- props, ropes, objectives ----

namespace rcvsim {
namespace {

// Where a world point lands in the full-screen front camera (top-left origin, px), with the
// camera built as the renderer builds it.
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

std::vector<std::string> g_warnings;
void collectWarnings(LogLevel level, const std::string& message) {
  if (level == LogLevel::Warning) g_warnings.push_back(message);
}

// Renders a snapshot twice (the slots lag one frame) and returns the HUD frame.
Image renderTwice(Renderer& renderer, const SimSnapshot& snapshot) {
  for (int i = 0; i < 2; ++i) renderer.render(snapshot, HudState{});
  return renderer.readFramebuffer();
}

std::filesystem::path modelsDir() {
  return std::filesystem::path(RCVSIM_SOURCE_DIR) / "assets/models";
}

TEST(Props, MeshDrawsTheModelInsteadOfTheBoxAndAMissingOneFallsBack) {
  if (!std::filesystem::exists(modelsDir() / "crate.gltf")) GTEST_SKIP() << "no crate.gltf";
  RendererSettings settings;
  settings.assets_dir = modelsDir().string();
  const Heightfield terrain = test::testTerrain();
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
  ShapeInfo box;
  box.half_extents = {0.5, 0.5, 0.5};
  const Vec3 centre(6.0, 0.0, terrain.heightAt(6.0, 0.0) + 0.5);
  BodySnapshot& prop = scene.add(BodyRole::Prop, box, centre, 0.4);
  const std::string crate = (modelsDir() / "crate.gltf").string();
  const std::string missing = (scratchDir("prop_missing") / "crate.gltf").string();
  const MeshId crate_mesh = scene.addMesh(crate), missing_mesh = scene.addMesh(missing);
  auto renderer = makeRenderer(terrain, {}, settings, scene.model);
  ASSERT_TRUE(renderer);

  const Image as_box = renderTwice(*renderer, scene.snapshot);
  prop.mesh = crate_mesh;
  const Image as_model = renderTwice(*renderer, scene.snapshot);
  const Eigen::Vector2f at = projectFront(scene.snapshot.vehicle.chassis, centre);
  ASSERT_GT(at.x(), 40);
  ASSERT_LT(at.x(), kWidth - 40);
  auto region = [&](const Image& i) { return i.crop(int(at.x()) - 30, int(at.y()) - 30, 60, 60); };
  EXPECT_GT(meanDifference(region(as_model), region(as_box)), 3.0);
  if (std::getenv("RCVSIM_RENDER_SHOTS"))
    (void)writePng((std::filesystem::temp_directory_path() / "rcvsim_crate.png").string(),
                   as_model);
  // the model fills the box: the screen far from it is the same (the top row shows the
  // cameras, which see the prop too)
  auto away = [&](const Image& i) { return i.crop(0, kHeight / 2, int(at.x()) - 60, 40); };
  EXPECT_LT(meanDifference(away(as_model), away(as_box)), 0.5);

  prop.mesh = missing_mesh;
  g_warnings.clear();
  const LogHandler previous = setLogHandler(collectWarnings);
  const Image fallback = renderTwice(*renderer, scene.snapshot);
  renderTwice(*renderer, scene.snapshot);
  setLogHandler(previous);
  EXPECT_EQ(meanDifference(fallback, as_box), 0.0);
  ASSERT_EQ(g_warnings.size(), 1u) << "warned once, through the log hook";
  EXPECT_NE(g_warnings[0].find(missing), std::string::npos) << g_warnings[0];
}

// The rope's yellow, lit or in shade: red over green well over blue (grass is greener, the sky
// bluer).
bool ropeColoured(const uint8_t* p) {
  return p[0] >= p[1] && p[1] > p[2] + 25 && p[0] > p[2] + 50;
}

// True when a rope-coloured pixel lies within 3 px of `at`.
bool ropeNear(const Image& image, const Eigen::Vector2f& at) {
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const int x = int(at.x()) + dx, y = int(at.y()) + dy;
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && ropeColoured(image.at(x, y)))
        return true;
    }
  return false;
}

TEST(Rope, TautIsStraightBetweenTheAnchorsAndSlackSags) {
  const Heightfield terrain = test::testTerrain();
  auto renderer = makeRenderer(terrain);
  ASSERT_TRUE(renderer);
  test::TestScene scene;
  // raised, so its front camera sees the rope below the row of camera slots
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0) + 1.5};
  const Pose& chassis = scene.snapshot.vehicle.chassis;
  double ground = -1e9;
  for (double y = -2.5; y <= 2.5; y += 0.25) ground = std::max(ground, terrain.heightAt(7.0, y));
  const Vec3 a(7.0, -2.5, ground + 1.3), b(7.0, 2.5, ground + 1.3);
  const Image without = renderTwice(*renderer, scene.snapshot);

  scene.snapshot.ropes.push_back({a, b, 5.0, 150.0});
  const Image taut = renderTwice(*renderer, scene.snapshot);
  for (double t : {0.2, 0.5, 0.8}) {
    const Eigen::Vector2f at = projectFront(chassis, a + t * (b - a));
    EXPECT_TRUE(ropeNear(taut, at)) << "t " << t << " at " << at.transpose();
    EXPECT_FALSE(ropeNear(without, at)) << "t " << t << " at " << at.transpose();
  }

  scene.snapshot.ropes[0] = {a, b, 5.6, 0.0};  // 0.6 m of slack
  const Image slack = renderTwice(*renderer, scene.snapshot);
  const double sag = 0.433 * std::sqrt(5.6 * 5.6 - 5.0 * 5.0);
  if (std::getenv("RCVSIM_RENDER_SHOTS")) {
    const auto dir = std::filesystem::temp_directory_path();
    (void)writePng((dir / "rcvsim_rope_taut.png").string(), taut);
    (void)writePng((dir / "rcvsim_rope_slack.png").string(), slack);
    (void)writePng((dir / "rcvsim_rope_none.png").string(), without);
  }
  const Vec3 middle = 0.5 * (a + b);
  EXPECT_FALSE(ropeNear(slack, projectFront(chassis, middle)));
  EXPECT_TRUE(ropeNear(slack, projectFront(chassis, middle - Vec3(0, 0, sag))));
  EXPECT_FALSE(ropeNear(without, projectFront(chassis, middle - Vec3(0, 0, sag))));
}

TEST(Props, FragmentHullsAreDrawn) {
  const Heightfield terrain = test::testTerrain();
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
  ShapeInfo piece;
  piece.kind = ShapeKind::ConvexHull;
  for (int i = 0; i < 30; ++i) {  // a lumpy piece of about 0.8 m
    const double u = i * 2.399963, v = std::acos(1.0 - 2.0 * (i + 0.5) / 30.0);
    const double r = 0.4 + 0.08 * std::sin(3.0 * i);
    piece.hull_points.push_back(
        {r * std::sin(v) * std::cos(u), r * std::sin(v) * std::sin(u), r * std::cos(v)});
  }
  // fragments' shapes are registered when their prop is cut, before any of them exists
  const ShapeId piece_shape = scene.addShape(piece);
  auto renderer = makeRenderer(terrain, {}, {}, scene.model);
  ASSERT_TRUE(renderer);
  const Image without = renderTwice(*renderer, scene.snapshot);
  const Vec3 centre(6.0, 0.5, terrain.heightAt(6.0, 0.5) + 0.5);
  scene.place(BodyRole::Fragment, piece_shape, centre, 0.2);
  const Image with = renderTwice(*renderer, scene.snapshot);
  const Eigen::Vector2f at = projectFront(scene.snapshot.vehicle.chassis, centre);
  auto region = [&](const Image& i) { return i.crop(int(at.x()) - 10, int(at.y()) - 10, 20, 20); };
  EXPECT_GT(meanDifference(region(with), region(without)), 10.0);
  if (std::getenv("RCVSIM_RENDER_SHOTS"))
    (void)writePng((std::filesystem::temp_directory_path() / "rcvsim_fragment.png").string(), with);
}

bool hasColour(const Image& image, const Rect& r, uint32_t rgba) {
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x)
      if ((pixel(image, x, y) & 0xffffffu) == (rgba & 0xffffffu)) return true;
  return false;
}

// Renders the training layer of `phase` over the HUD, twice (the slots lag a frame).
Image renderWithUi(Renderer& renderer, UiLayer& ui, TrainingUi& training, SessionPhase phase,
                   const SimSnapshot& snap) {
  for (int i = 0; i < 2; ++i) {
    ui.beginFrame(kWidth, kHeight, 1.0 / 60.0, UiInput{});
    (void)training.draw(phase, snap, renderer.layout(), UiInput{});
    renderer.render(snap, HudState{}, &ui);
  }
  return renderer.readFramebuffer();
}

TEST(HudFrame, ShowsObjectivesAndTheOutcome) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto renderer = makeRenderer(terrain, {}, {}, scene->model);
  ASSERT_TRUE(renderer);
  UiLayerSettings look;
  look.height = kHeight;
  auto ui = UiLayer::create(look);
  ASSERT_TRUE(ui.ok()) << ui.describeErrors();
  SessionInfo info;
  info.name = "Test yard";
  TrainingUi training(info);
  const Image plain =
      renderWithUi(*renderer, *ui.value(), training, SessionPhase::Driving, scene->snapshot);
  const auto objective = [](const char* text, ObjectiveState state) {
    ObjectiveSnapshot o;
    o.description = text;
    o.state = state;
    return o;
  };
  scene->snapshot.objectives = {objective("Reach the yard", ObjectiveState::Done),
                                objective("Stay below 10 km/h", ObjectiveState::Failed),
                                objective("Tow the car", ObjectiveState::Current)};
  const Image driving =
      renderWithUi(*renderer, *ui.value(), training, SessionPhase::Driving, scene->snapshot);
  scene->snapshot.run_state = RunState::Failure;
  const Image ended =
      renderWithUi(*renderer, *ui.value(), training, SessionPhase::Ended, scene->snapshot);
  const int top = renderer->layout().slots[0].h;
  const Rect panel{0, top, kWidth / 2, kHeight / 3},
      centre{kWidth / 4, kHeight / 6, kWidth / 2, kHeight / 2};
  // the objectives panel marks each line in its state's colour, as the world's markers do
  EXPECT_TRUE(hasColour(driving, panel, kObjectiveDoneRgba));
  EXPECT_TRUE(hasColour(driving, panel, kObjectiveFailedRgba));
  EXPECT_TRUE(hasColour(driving, panel, kObjectiveCurrentRgba));
  EXPECT_FALSE(hasColour(plain, panel, kObjectiveDoneRgba));
  // the end screen says FAILED in the failure colour, where driving showed no such thing
  EXPECT_TRUE(hasColour(ended, centre, kObjectiveFailedRgba));
  EXPECT_FALSE(hasColour(plain, centre, kObjectiveFailedRgba));
  if (std::getenv("RCVSIM_RENDER_SHOTS")) {
    const auto tmp = std::filesystem::temp_directory_path();
    (void)writePng((tmp / "rcvsim_objectives.png").string(), driving);
    (void)writePng((tmp / "rcvsim_end_screen.png").string(), ended);
  }
}

}  // namespace
}  // namespace rcvsim

// ---- dust ----

namespace rcvsim {
namespace {

constexpr double kDustRgb[3] = {0.55 * 255, 0.48 * 255, 0.38 * 255};

// Mean distance per channel of a region's pixels from the dust colour.
double distanceFromDust(const Image& image) {
  double sum = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) sum += std::abs(double(image.rgba[i + c]) - kDustRgb[c]);
  return sum / double(image.rgba.size() / 4 * 3);
}

// A cloud of `count` sprites around `centre` (deterministic).
void addCloud(SimSnapshot& snap, const Vec3& centre, double extent, int count) {
  for (int i = 0; i < count; ++i) {
    const double u = i * 2.399963, v = std::acos(1.0 - 2.0 * (i + 0.5) / count);
    const double r = extent * std::cbrt((i + 0.5) / count);
    DustSnapshot d;
    d.position =
        centre + r * Vec3(std::sin(v) * std::cos(u), std::sin(v) * std::sin(u), 0.5 * std::cos(v));
    d.radius = 1.0;
    d.opacity = 0.35;
    snap.dust.push_back(d);
  }
}

TEST(Dust, DenseCloudInFrontVeilsTheFrontViewAndItsSlot) {
  const Heightfield terrain = test::testTerrain();
  auto renderer = makeRenderer(terrain);
  ASSERT_TRUE(renderer);
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
  const Vec3 centre(5.0, 0.0, terrain.heightAt(5.0, 0.0) + 0.4);
  const Image clear = renderTwice(*renderer, scene.snapshot);
  HudState third;  // the front camera in its small window
  third.active_view = thirdPersonView(5);
  for (int i = 0; i < 2; ++i) renderer->render(scene.snapshot, third);
  const Image clear_slot = renderer->readSlotImage(2);

  addCloud(scene.snapshot, centre, 1.5, 80);
  const Image dusty = renderTwice(*renderer, scene.snapshot);
  for (int i = 0; i < 2; ++i) renderer->render(scene.snapshot, third);
  const Image dusty_slot = renderer->readSlotImage(2);
  if (std::getenv("RCVSIM_RENDER_SHOTS")) {
    const auto dir = std::filesystem::temp_directory_path();
    (void)writePng((dir / "rcvsim_dust_front.png").string(), dusty);
    (void)writePng((dir / "rcvsim_dust_slot.png").string(), dusty_slot);
  }
  const Eigen::Vector2f at = projectFront(scene.snapshot.vehicle.chassis, centre);
  ASSERT_GT(at.x(), 60);
  ASSERT_LT(at.x(), kWidth - 60);
  ASSERT_GT(at.y(), 100);  // below the row of slots
  ASSERT_LT(at.y(), kHeight - 40);
  auto region = [&](const Image& i) { return i.crop(int(at.x()) - 25, int(at.y()) - 25, 50, 50); };
  const double before = distanceFromDust(region(clear)), after = distanceFromDust(region(dusty));
  EXPECT_LT(after, 0.5 * before) << "before " << before << " after " << after;
  EXPECT_LT(after, 25.0);
  // the vehicle's camera sees it too, in its small window
  // (the same camera at a fifth of the size: the cloud lands at a fifth of `at`)
  const int sx = int(at.x() * clear_slot.width / kWidth),
            sy = int(at.y() * clear_slot.height / kHeight);
  auto middle = [&](const Image& i) { return i.crop(sx - 6, sy - 6, 12, 12); };
  const double slot_before = distanceFromDust(middle(clear_slot));
  const double slot_after = distanceFromDust(middle(dusty_slot));
  EXPECT_LT(slot_after, 0.6 * slot_before) << slot_before << " -> " << slot_after;
  // far from the cloud nothing changed
  auto corner = [&](const Image& i) { return i.crop(0, kHeight - 40, 60, 40); };
  EXPECT_LT(meanDifference(corner(clear), corner(dusty)), 0.5);
}

TEST(Dust, SpritesBehindAWallAreHidden) {
  const Heightfield terrain = test::testTerrain();
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
  ShapeInfo wall;
  wall.kind = ShapeKind::Box;
  wall.half_extents = {0.2, 3.0, 2.0};
  const Vec3 wall_at(5.0, 0.0, terrain.heightAt(5.0, 0.0) + 1.5);
  scene.add(BodyRole::Obstacle, wall, wall_at, 0.0);
  auto renderer = makeRenderer(terrain, {}, {}, scene.model);
  ASSERT_TRUE(renderer);
  const Image bare = renderTwice(*renderer, scene.snapshot);
  // a thick cloud 3 m behind the wall, as large on screen as the wall
  addCloud(scene.snapshot, wall_at + Vec3(3.0, 0.0, 0.0), 1.2, 80);
  const Image hidden = renderTwice(*renderer, scene.snapshot);
  const Eigen::Vector2f at = projectFront(scene.snapshot.vehicle.chassis, wall_at);
  // below the camera row, whose active slot shows the main view in miniature
  const int top = std::max(int(at.y()) - 25, renderer->layout().slots[0].h + 2);
  auto region = [&](const Image& i) { return i.crop(int(at.x()) - 25, top, 50, 50); };
  EXPECT_LT(meanDifference(region(bare), region(hidden)), 0.5);
  // the same cloud in front of the wall shows
  scene.snapshot.dust.clear();
  addCloud(scene.snapshot, wall_at - Vec3(2.0, 0.0, 0.0), 1.2, 80);
  const Image shown = renderTwice(*renderer, scene.snapshot);
  EXPECT_GT(meanDifference(region(bare), region(shown)), 5.0);
}

// A camera inside a cloud is veiled by every sprite around it, each a screenful of blending:
// one veil, as opaque as they are together, stands for them.
TEST(Dust, SpritesAroundTheCameraVeilAsOne) {
  const Heightfield terrain = test::testTerrain();
  auto renderer = makeRenderer(terrain);
  ASSERT_TRUE(renderer);
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
  const Pose& chassis = scene.snapshot.vehicle.chassis;
  const CameraMount front = TrackedVehicleSettings{}.cameras[2];
  // just ahead of the front camera, on its axis: each sprite is as opaque as it is at the
  // screen's centre
  const Vec3 eye = chassis.transformPoint(front.position);
  const Vec3 ahead = chassis.orientation *
                     Quat(Eigen::AngleAxisd(-front.yaw_deg * M_PI / 180.0, Vec3::UnitZ())) *
                     Vec3::UnitX();
  auto cloud = [&](int sprites) {
    SimSnapshot snap = scene.snapshot;
    for (int i = 0; i < sprites; ++i) {
      DustSnapshot d;
      d.position = eye + ahead * (0.02 + 0.01 * i);
      d.radius = 2.0;
      d.opacity = 0.3;
      snap.dust.push_back(d);
    }
    return snap;
  };
  auto centre = [&](const SimSnapshot& snap) {
    const Image image = renderTwice(*renderer, snap);
    return Eigen::Vector3d(image.at(kWidth / 2, kHeight / 2)[0],
                           image.at(kWidth / 2, kHeight / 2)[1],
                           image.at(kWidth / 2, kHeight / 2)[2]);
  };
  const Eigen::Vector3d bare = centre(cloud(0)), one = centre(cloud(1)), four = centre(cloud(4));
  // over blending: one = dust a + bare (1 - a); four sprites let (1 - a)^4 of the scene through
  const Eigen::Vector3d dust = (one - 0.7 * bare) / 0.3;
  const Eigen::Vector3d expected = dust * (1.0 - std::pow(0.7, 4)) + bare * std::pow(0.7, 4);
  EXPECT_LT((four - expected).cwiseAbs().maxCoeff(), 4.0)
      << four.transpose() << " against " << expected.transpose();
  EXPECT_GT((four - bare).norm(), 20.0);  // the veil shows
  // and costs the main view one sprite's triangles, not four
  const SimSnapshot four_sprites = cloud(4);
  const int64_t without = renderer->render(cloud(0), HudState{}).views.front().triangles;
  EXPECT_EQ(renderer->render(four_sprites, HudState{}).views.front().triangles, without + 6);
}

TEST(Dust, EmptyOrTransparentDustDrawsNothing) {
  const Heightfield terrain = test::testTerrain();
  auto renderer = makeRenderer(terrain);
  ASSERT_TRUE(renderer);
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
  const Image bare = renderTwice(*renderer, scene.snapshot);
  const FrameStats bare_stats = renderer->render(scene.snapshot, HudState{});
  DustSnapshot clear;
  clear.position = {5.0, 0.0, terrain.heightAt(5.0, 0.0) + 1.0};
  clear.opacity = 0.0;
  scene.snapshot.dust.push_back(clear);
  DustSnapshot behind = clear;  // behind every camera but the rear ones... far behind all
  behind.position = {0.0, 0.0, -500.0};
  behind.opacity = 0.5;
  scene.snapshot.dust.push_back(behind);
  EXPECT_EQ(meanDifference(bare, renderTwice(*renderer, scene.snapshot)), 0.0);
  EXPECT_EQ(renderer->render(scene.snapshot, HudState{}).draw_calls, bare_stats.draw_calls);
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

// Past the overdraw budget the cloud is drawn with fewer, denser sprites: it must veil the view
// about as much as when every sprite is drawn.
TEST(Dust, ThinnedCloudVeilsAboutAsMuchAsTheFullOne) {
  const Heightfield terrain = test::testTerrain();
  test::TestScene scene;
  scene.snapshot.vehicle.chassis.position = {0.0, 0.0, terrain.heightAt(0, 0)};
  const Vec3 centre(5.0, 0.0, terrain.heightAt(5.0, 0.0) + 0.4);
  addCloud(scene.snapshot, centre, 1.5, 300);
  for (DustSnapshot& d : scene.snapshot.dust) d.opacity = 0.1;
  RendererSettings all, thinned;
  all.dust_overdraw = 1000.0;
  thinned.dust_overdraw = 1.0;
  auto a = makeRenderer(terrain, {}, all), b = makeRenderer(terrain, {}, thinned);
  ASSERT_TRUE(a && b);
  SimSnapshot clear = scene.snapshot;
  clear.dust.clear();
  const int64_t scene_triangles = a->render(clear, HudState{}).views[0].triangles;
  const int64_t full = a->render(scene.snapshot, HudState{}).views[0].triangles - scene_triangles;
  const int64_t thin = b->render(scene.snapshot, HudState{}).views[0].triangles - scene_triangles;
  EXPECT_EQ(full, 300 * 6);  // the main view's sprites, 6 triangles each
  EXPECT_LT(thin, full / 3);
  const Image full_image = renderTwice(*a, scene.snapshot);
  const Image thin_image = renderTwice(*b, scene.snapshot);
  const Eigen::Vector2f at = projectFront(scene.snapshot.vehicle.chassis, centre);
  auto region = [&](const Image& i) { return i.crop(int(at.x()) - 40, int(at.y()) - 25, 80, 50); };
  EXPECT_LT(std::abs(distanceFromDust(region(full_image)) - distanceFromDust(region(thin_image))),
            8.0);
  EXPECT_LT(distanceFromDust(region(thin_image)), 30.0);
}

}  // namespace
}  // namespace rcvsim

// ---- golden image with dust and vegetation ----

namespace rcvsim {
namespace {

// The fixed scene on painted ground: a gravel pad under the vehicle on grassland, with grass,
// bushes, trees and rocks ahead of the front camera and a dust cloud drifting across it.
struct SceneryScene {
  std::unique_ptr<test::TestScene> scene = test::testScene();
  Scenery scenery;
  SceneryScene() {
    const Heightfield terrain = test::testTerrain();
    SurfaceLayer grass = defaultSurfaceLayer(GroundKind::Grass),
                 pad = defaultSurfaceLayer(GroundKind::Gravel);
    pad.zone = Zone{0, 0, 5};
    scenery.surfaces = {grass, pad};
    scenery.wind = {2.0, 1.0, 0.0};
    const struct {
      PlantKind kind;
      double x, y, scale;
    } placed[] = {{PlantKind::Tree, 14, 2, 1.0},  {PlantKind::Tree, 18, 9, 1.2},
                  {PlantKind::Tree, 11, -5, 0.8}, {PlantKind::Bush, 7, 3.5, 1.0},
                  {PlantKind::Bush, 9, -2, 1.2},  {PlantKind::Rock, 6, -1.5, 0.9},
                  {PlantKind::Rock, 12, 5, 0.6}};
    for (const auto& p : placed)
      scenery.plants.push_back(
          {p.kind, {p.x, p.y, terrain.heightAt(p.x, p.y)}, p.x * 0.7, p.scale});
    for (int i = 0; i < 60; ++i) {
      const double x = 5.5 + 0.4 * (i % 10), y = -3.0 + 0.7 * (i / 10);
      scenery.plants.push_back({PlantKind::Grass, {x, y, terrain.heightAt(x, y)}, i * 1.3, 1.2});
    }
    SimSnapshot& snap = scene->snapshot;
    for (int i = 0; i < 24; ++i) {
      DustSnapshot d;
      d.position = {4.0 + 0.3 * i, 1.5 - 0.2 * i,
                    terrain.heightAt(4.0 + 0.3 * i, 0) + 0.6 + 0.05 * i};
      d.radius = 0.8 + 0.03 * i;
      d.opacity = 0.3;
      snap.dust.push_back(d);
    }
  }
};

RendererSettings sceneryGoldenSettings() {
  RendererSettings s = goldenSettings();
  s.assets_dir = modelsDir().string();
  return s;
}

TEST(Golden, SceneryWithDustAndVegetationMatchesTheCheckedInImage) {
  if (!std::filesystem::exists(modelsDir() / "tree.gltf")) GTEST_SKIP() << "no assets/models";
  SceneryScene s;
  const Image frame = renderGolden({}, sceneryGoldenSettings(), *s.scene, s.scenery);
  expectGolden(frame, "scenery_320x180.png");
}

TEST(Golden, SceneryWithoutPlantsOrDustOrPaintFailsTheComparison) {
  if (std::getenv("RCVSIM_UPDATE_GOLDEN")) GTEST_SKIP();
  if (!std::filesystem::exists(modelsDir() / "tree.gltf")) GTEST_SKIP() << "no assets/models";
  const Image reference = readGolden("scenery_320x180.png");
  auto score = [&](const SceneryScene& s) {
    return psnr(renderGolden({}, sceneryGoldenSettings(), *s.scene, s.scenery), reference);
  };
  SceneryScene no_plants, no_dust, no_paint, calm;
  no_plants.scenery.plants.clear();
  no_dust.scene->snapshot.dust.clear();
  no_paint.scenery.surfaces.clear();
  calm.scenery.wind = Vec3::Zero();
  EXPECT_LT(score(no_plants), kGoldenPsnr);
  EXPECT_LT(score(no_dust), kGoldenPsnr);
  EXPECT_LT(score(no_paint), kGoldenPsnr);
  // the plants sway in the wind: still air bends them differently
  EXPECT_LT(score(calm), 60.0);
  EXPECT_LT(score(calm), score(SceneryScene{}));
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

// The editor closes its views before a test drive opens its own, and the drive's loading screen
// draws the UI layer in between. The UI layer puts back the program it found bound: a program
// of the closed views would be a deleted name by then, its restore a GL error, and the drive's
// views would fail to build ("OpenGL error while creating GPU resources").
TEST(RendererTeardown, ViewsClosedUnderTheUiLayerLeaveTheNextViewsBuildable) {
  const Heightfield terrain = test::testTerrain();
  auto scene = test::testScene();
  auto first = makeRenderer(terrain, {}, {}, scene->model);  // makes the context current
  ASSERT_TRUE(first);
  UiLayerSettings look;
  look.height = kHeight;
  auto ui = UiLayer::create(look);
  ASSERT_TRUE(ui.ok()) << ui.describeErrors();
  TrainingUi training(SessionInfo{});
  (void)renderWithUi(*first, *ui.value(), training, SessionPhase::Driving, scene->snapshot);
  first.reset();
  // a loading screen: the UI layer alone
  ui.value()->beginFrame(kWidth, kHeight, 1.0 / 60.0, UiInput{});
  (void)training.draw(SessionPhase::Loading, scene->snapshot, HudLayout{}, UiInput{});
  ui.value()->draw();
  auto next = makeRenderer(terrain, {}, {}, scene->model);
  EXPECT_TRUE(next) << "the next views could not be built after the first were closed";
}

}  // namespace
}  // namespace rcvsim
