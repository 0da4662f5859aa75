// The scenario editor in a real window (under Xvfb), used as an instructor uses it: clicks on its
// menus and on the ground, drags, typed values and keys, as synthetic SDL events between frames.
// The menus' places are those of a 1280x720 window with the shipped fonts (DejaVu Sans).
#include <SDL.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app_paths.h"
#include "check.h"
#include "editor_session.h"
#include "launcher_session.h"
#include "options.h"
#include "rcvsim/sim/recording.h"
#include "window_driver.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using test::chord;
using test::click;
using test::frames;
using test::framesUntil;
using test::tap;
using test::type;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
// the menu bar's Add, its Objective entry, and that submenu's first kind (reach_zone)
constexpr float kAddMenu[] = {112, 11};
constexpr float kObjectiveEntry[] = {130, 123};
constexpr float kReachZoneEntry[] = {264, 123};
// the form's value column, and its first row's middle (rows are 21 px apart)
constexpr float kValueColumn = 1140;
constexpr float kFirstRow = 106;
constexpr float kRowStep = 21;

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

AppOptions editorOptions(const fs::path& file) {
  AppOptions options;
  options.edit_path = file.string();
  options.width = kWidth;
  options.height = kHeight;
  options.mute = true;
  return options;
}

std::unique_ptr<EditorSession> openEditor(const fs::path& file) {
  auto made = EditorSession::create(editorOptions(file), findAppPaths());
  EXPECT_TRUE(made) << made.describeErrors();
  return made ? std::move(made).value() : nullptr;
}

// a click at a ground point, where the editor's camera shows it now
void clickGround(EditorSession& s, GroundPoint at) {
  const std::optional<ScreenPoint> p = s.screenPointOf(at);
  ASSERT_TRUE(p);
  click(p->x, p->y);
  frames(s, 2);
}

fs::path freshFolder(const char* name) {
  const fs::path dir = fs::path(testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(EditorWindow, AZonePlacedByMouseMakesAReachZoneObjectiveThatSavesAndChecksClean) {
  const fs::path file = freshFolder("rcvsim_editor_zone") / "drill.toml";
  std::unique_ptr<EditorSession> s = openEditor(file);
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->model().dirty());  // a new file: the empty yard, not saved yet
  frames(*s, 3);
  tap(SDL_SCANCODE_T);  // the plan view
  frames(*s, 2);
  // Add > Objective > reach_zone, then a click on the ground places its zone there
  click(kAddMenu[0], kAddMenu[1]);
  frames(*s, 2);
  test::pointTo(kObjectiveEntry[0], kObjectiveEntry[1]);
  frames(*s, 3);
  click(kReachZoneEntry[0], kReachZoneEntry[1]);
  frames(*s, 2);
  ASSERT_EQ(s->model().scenario().sim.objectives.size(), 1u);
  clickGround(*s, {-8.2, 6.1});
  const std::vector<Objective>& objectives = s->model().scenario().sim.objectives;
  ASSERT_EQ(objectives.size(), 2u) << "the click on the ground placed nothing";
  EXPECT_EQ(objectives[1].kind, ObjectiveKind::ReachZone);
  // snapped to the half-metre grid
  EXPECT_DOUBLE_EQ(objectives[1].zone->centre.x(), -8.0);
  EXPECT_DOUBLE_EQ(objectives[1].zone->centre.y(), 6.0);
  EXPECT_EQ(s->selected(), "objectives[1]");
  chord(SDL_SCANCODE_S, KMOD_LCTRL);
  frames(*s, 2);
  EXPECT_FALSE(s->model().dirty());
  EXPECT_NE(readAll(file).find("zone = { x = -8.0, y = 6.0, radius = 3.0 }"), std::string::npos)
      << readAll(file);
  EXPECT_EQ(checkFiles({file.string()}, findAppPaths()), 0);
}

TEST(EditorWindow, ABadValueTypedShowsTheLoadersMessageAndIsNotSaved) {
  const fs::path dir = freshFolder("rcvsim_editor_bad_value");
  const fs::path file = dir / "tow_and_recover.toml";
  fs::copy_file(fs::path(RCVSIM_SOURCE_DIR) / "scenarios/tow_and_recover.toml", file);
  const std::string original = readAll(file);
  std::unique_ptr<EditorSession> s = openEditor(file);
  ASSERT_TRUE(s);
  frames(*s, 3);
  // the disabled car, clicked where it stands: its form
  const PropDef& car = s->model().scenario().sim.props[0];
  clickGround(*s, car.pose.position.head<2>());
  ASSERT_EQ(s->selected(), "props[0]");
  // its mass, the form's fifth key (sorted: breakable.material, .threshold, carryable, kind)
  click(kValueColumn, kFirstRow + 4 * kRowStep);
  frames(*s, 2);
  type("-5");
  tap(SDL_SCANCODE_RETURN);
  frames(*s, 2);
  ASSERT_FALSE(s->errors().empty()) << "the bad mass was taken";
  EXPECT_NE(s->errors().front().find("props[0].mass: value -5 is out of range [0, 100000]"),
            std::string::npos)
      << s->errors().front();
  EXPECT_FALSE(s->model().dirty());
  chord(SDL_SCANCODE_S, KMOD_LCTRL);
  frames(*s, 2);
  EXPECT_EQ(readAll(file), original);
}

TEST(EditorWindow, APropDraggedMovesAndCtrlZPutsItBack) {
  const fs::path dir = freshFolder("rcvsim_editor_drag");
  const fs::path file = dir / "tow_and_recover.toml";
  fs::copy_file(fs::path(RCVSIM_SOURCE_DIR) / "scenarios/tow_and_recover.toml", file);
  std::unique_ptr<EditorSession> s = openEditor(file);
  ASSERT_TRUE(s);
  frames(*s, 3);
  const GroundPoint barrel = s->model().scenario().sim.props[1].pose.position.head<2>();
  const std::optional<ScreenPoint> from = s->screenPointOf(barrel);
  const std::optional<ScreenPoint> to = s->screenPointOf(barrel + GroundPoint(3.0, -2.0));
  ASSERT_TRUE(from && to);
  test::pointTo(from->x, from->y);
  test::button(from->x, from->y, true);
  frames(*s, 1);
  for (int i = 1; i <= 5; ++i) {
    test::pointTo(from->x + (to->x - from->x) * i / 5, from->y + (to->y - from->y) * i / 5);
    frames(*s, 1);
  }
  test::button(to->x, to->y, false);
  frames(*s, 2);
  const Vec3 moved = s->model().scenario().sim.props[1].pose.position;
  EXPECT_NEAR(moved.x(), barrel.x() + 3.0, 0.26);
  EXPECT_NEAR(moved.y(), barrel.y() - 2.0, 0.26);
  chord(SDL_SCANCODE_Z, KMOD_LCTRL);
  frames(*s, 2);
  EXPECT_DOUBLE_EQ(s->model().scenario().sim.props[1].pose.position.x(), barrel.x());
  chord(SDL_SCANCODE_Y, KMOD_LCTRL);
  frames(*s, 2);
  EXPECT_NEAR(s->model().scenario().sim.props[1].pose.position.x(), barrel.x() + 3.0, 0.26);
  // closing the window with the move not saved warns once; the second close closes
  SDL_Event close{};
  close.type = SDL_QUIT;
  ASSERT_EQ(SDL_PushEvent(&close), 1);
  EXPECT_TRUE(s->frame()) << "a stray close lost the edits without a word";
  ASSERT_EQ(SDL_PushEvent(&close), 1);
  EXPECT_FALSE(s->frame());
  EXPECT_TRUE(s->windowClosed());
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

TEST(EditorWindow, F5DrivesTheScenarioInTheWindowAndComesBackWhereTheEditorWas) {
  const fs::path file = freshFolder("rcvsim_editor_drive") / "yard.toml";
  std::unique_ptr<EditorSession> s = openEditor(file);
  ASSERT_TRUE(s);
  frames(*s, 3);
  click(kValueColumn - 1000, 84);  // the spawn, first in the scene's list
  frames(*s, 2);
  ASSERT_EQ(s->selected(), "spawn");
  tap(SDL_SCANCODE_F5);
  ASSERT_TRUE(framesUntil(
      *s, [&] { return s->driving(); }, 20));
  // the briefing, then the pause menu's last entry: back to the editor
  tap(SDL_SCANCODE_RETURN);
  frames(*s, 5);
  tap(SDL_SCANCODE_ESCAPE);
  frames(*s, 3);
  tap(SDL_SCANCODE_UP);
  frames(*s, 2);
  tap(SDL_SCANCODE_RETURN);
  frames(*s, 3);
  // leaving a run midway asks once more
  tap(SDL_SCANCODE_UP);
  frames(*s, 2);
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      *s, [&] { return !s->driving(); }, 20))
      << "the drive did not end";
  frames(*s, 3);
  EXPECT_EQ(s->selected(), "spawn");
  EXPECT_TRUE(s->model().dirty());  // the drive ran the text as edited; nothing was saved
  EXPECT_FALSE(fs::exists(file));
  // the drive's copy of the text beside the file is gone
  EXPECT_FALSE(fs::exists(file.parent_path() / ".yard.test-drive.toml"));
}

TEST(EditorWindow, ADriveThatSucceededIsKeptAsTheExpertRun) {
  const fs::path dir = freshFolder("rcvsim_editor_expert");
  const fs::path file = dir / "yard.toml";
  const fs::path script = dir / "full_ahead.toml";
  std::ofstream(script) << "[[command]]\nat = 0\nthrottle = 1\n";
  AppOptions options = editorOptions(file);
  options.autopilot = "script:" + script.string();
  auto made = EditorSession::create(options, findAppPaths());
  ASSERT_TRUE(made) << made.describeErrors();
  EditorSession& s = *made.value();
  frames(s, 3);
  chord(SDL_SCANCODE_S, KMOD_LCTRL);
  frames(s, 2);
  tap(SDL_SCANCODE_F5);
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.driving(); }, 20));
  tap(SDL_SCANCODE_RETURN);  // the briefing; the script drives into the yard's zone
  frames(s, 3);
  // the end screen's last entry goes back to the editor
  ASSERT_TRUE(framesUntil(
      s, [&] { return s.drivingPhase() == SessionPhase::Ended; }, 60));
  tap(SDL_SCANCODE_UP);
  frames(s, 2);
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      s, [&] { return !s.driving(); }, 20));
  frames(s, 3);
  // Test > Record the expert run
  click(210, 11);
  frames(s, 2);
  click(260, 60);
  frames(s, 3);
  const fs::path expert = dir / "experts" / "yard.rec";
  ASSERT_TRUE(fs::exists(expert));
  Result<Recording> recording = readRecording(expert.string());
  ASSERT_TRUE(recording) << recording.describeErrors();
  // the scenario as saved: reports compare trainees with it
  std::ifstream in(file);
  EXPECT_EQ(recording->scenario_text, std::string(std::istreambuf_iterator<char>(in), {}));
  EXPECT_GT(recording->frame_count, 0u);
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

TEST(EditorWindow, TheLauncherOpensTheEditorAndTheEditorGivesTheWindowBack) {
  const fs::path dir = freshFolder("rcvsim_editor_launcher");
  AppOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.mute = true;
  options.records = (dir / "records.sqlite").string();
  auto made = LauncherSession::create(options, findAppPaths());
  ASSERT_TRUE(made) << made.describeErrors();
  LauncherSession& l = *made.value();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(l.frame());
  ASSERT_EQ(l.ui().screen(), LauncherUi::Screen::SignIn);
  // the sign-in menu's entry before Quit, which is its last (the menu wraps)
  tap(SDL_SCANCODE_UP);
  ASSERT_TRUE(l.frame());
  tap(SDL_SCANCODE_UP);
  ASSERT_TRUE(l.frame());
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      l, [&] { return l.ui().screen() == LauncherUi::Screen::EditScenario; }, 5));
  tap(SDL_SCANCODE_RETURN);  // the first scenario listed
  ASSERT_TRUE(framesUntil(
      l, [&] { return l.editor() != nullptr; }, 10));
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(l.frame());
  EXPECT_FALSE(l.editor()->model().dirty());
  chord(SDL_SCANCODE_Q, KMOD_LCTRL);
  ASSERT_TRUE(framesUntil(
      l, [&] { return l.editor() == nullptr; }, 10));
  ASSERT_TRUE(l.frame());
  EXPECT_EQ(l.ui().screen(), LauncherUi::Screen::SignIn);
}

}  // namespace
}  // namespace rcvsim
