// A fresh install as a new trainee meets it, in the window under Xvfb and by keyboard only: the
// launcher opens on the sign-in screen (nobody on the roster), the trainee adds themselves by
// typing their name, starts the course's first exercise from the launcher, passes it driving
// carefully in the low gear its briefing advises, sees the next exercise offered on the end screen,
// goes back to the launcher and finds the second exercise open; `rcvsim records list` shows that
// attempt with the score its report.json has.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/app_process.h"
#include "app_paths.h"
#include "careful_driver.h"
#include "launcher_session.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using test::framesUntil;
using test::tap;
using test::type;

std::string stateOf(const LauncherSession& l, size_t exercise) {
  const LauncherView v = l.view();
  return v.courses.empty() ? "" : v.courses[0].exercises.at(exercise).state;
}

TEST(LauncherWalk, ANewTraineeSignsInPassesTheFirstExerciseAndSeesTheSecondOpen) {
  const fs::path dir = test::scratchFolder("launcher_walk");
  // a fresh install: no records, no settings, its runs/ folder in a folder of its own
  setenv("XDG_DATA_HOME", (dir / "data").c_str(), 1);
  setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
  const fs::path before = fs::current_path();
  fs::current_path(dir);
  const AppPaths paths = findAppPaths();
  AppOptions options;
  options.width = 960;
  options.height = 540;
  options.mute = true;
  options.quiet = true;
  auto made = LauncherSession::create(options, paths);
  ASSERT_TRUE(made.ok()) << made.describeErrors();
  LauncherSession& l = *made.value();
  test::frames(l, 3);
  EXPECT_EQ(l.ui().screen(), LauncherUi::Screen::SignIn);
  EXPECT_TRUE(l.view().roster.empty());
  // "Add a trainee" is the first entry on an empty roster
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      l, [&] { return l.ui().typing(); }, 5));
  type("Ana Kova");
  type("č");  // a name is typed as the desktop's input method gives it, in pieces
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      l, [&] { return l.ui().screen() == LauncherUi::Screen::Home; }, 5));
  EXPECT_EQ(l.view().trainee, "Ana Kovač");
  EXPECT_EQ(stateOf(l, 0), "open");
  EXPECT_EQ(stateOf(l, 1), "locked");
  // "Next exercise: Training yard", first on the launcher
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      l, [&] { return l.exercise() && l.exercise()->phase() == SessionPhase::Briefing; }, 60));
  TrainingSession& yard = *l.exercise();
  EXPECT_EQ(yard.scenario().name, "Training yard");
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      l, [&] { return yard.phase() == SessionPhase::Driving; }, 5));
  Result<std::vector<PlanLeg>> legs =
      readPlan(std::string(RCVSIM_SOURCE_DIR) + "/tests/scenario/plans/training_yard.toml");
  ASSERT_TRUE(legs.ok()) << legs.describeErrors();
  // the yard's briefing advises the low gear, which tops out at 2.5 km/h, below its 4.5 km/h
  // limit: a trainee who follows it walks the yard flat out in it (and a slow machine, whose
  // frames come far apart, cannot push them past the limit)
  for (PlanLeg& leg : legs.value()) leg.gear = Gear::Low, leg.throttle = 1.0;
  PlanDriver plan(legs.value());
  test::driveToTheEnd(yard, plan, true);
  ASSERT_EQ(yard.phase(), SessionPhase::Ended);
  EXPECT_EQ(yard.attempt().resultName(), std::string("success"))
      << "at " << yard.simulation().time() << " s: "
      << (yard.events().empty() ? "" : describeEvent(yard.events().back(), yard.scenario().sim));
  const std::string report_folder = yard.attempt().reportFolder();
  ASSERT_FALSE(report_folder.empty());
  // the pass opened the hurdle: the end screen offers it first, and the launcher lists it open
  ASSERT_NE(yard.offeredNextExercise(), nullptr);
  EXPECT_EQ(yard.offeredNextExercise()->id, "hurdle");
  test::frames(l, 2);
  const Image end = test::shot(yard, "launcher_walk_end.png");
  EXPECT_GT(end.width, 0);
  tap(SDL_SCANCODE_UP);  // the menu wraps: its last entry is "Back to the exercises"
  tap(SDL_SCANCODE_RETURN);
  ASSERT_TRUE(framesUntil(
      l, [&] { return !l.exercise(); }, 10));
  EXPECT_EQ(l.ui().screen(), LauncherUi::Screen::Home);
  EXPECT_EQ(stateOf(l, 0), "passed");
  EXPECT_EQ(stateOf(l, 1), "open");
  EXPECT_EQ(l.attempts(), 1);
  // the records list that attempt with its report's score
  const nlohmann::json report =
      nlohmann::json::parse(std::ifstream(fs::path(report_folder) / "report.json"), nullptr, false);
  ASSERT_TRUE(report.is_object());
  char score[32];
  std::snprintf(score, sizeof score, "%5.1f", report["score"]["total"].get<double>());
  const test::AppRun list = test::runApp(RCVSIM_APP, {"records", "list"}, dir.string(),
                                         {{"XDG_DATA_HOME", (dir / "data").c_str()}});
  EXPECT_EQ(list.exit, 0) << list.output;
  EXPECT_NE(list.output.find("mv3_operator/yard             success    " + std::string(score) +
                             "  passed"),
            std::string::npos)
      << list.output;
  EXPECT_NE(list.output.find("hurdle             open"), std::string::npos) << list.output;
  made.value().reset();
  fs::current_path(before);
}

}  // namespace
}  // namespace rcvsim
