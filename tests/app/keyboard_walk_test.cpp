// Every shipped scenario walked as a careful first-timer walks it: in the window under Xvfb,
// with the keyboard only (synthetic SDL key events between frames, through the bindings and
// their ramps), along the scenario's plan (tests/scenario/plans/<name>.toml), reading only what
// the HUD shows: the speed, the gear and the speed limit. A careful driver holds W only while
// below its leg's pace and below 85 % of any speed limit in force, steers with A and D, changes
// gear with G when its leg asks, presses T and E on arrival, and lets go to stop. A careless one
// holds W in the normal gear all the way. The careful walk must succeed and the careless one
// must not: an exercise a first-timer who reads the briefing passes, and one who ignores it
// fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "app_paths.h"
#include "careful_driver.h"
#include "options.h"
#include "plan_driver.h"
#include "training_session.h"
#include "window_driver.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using test::framesUntil;
using test::tap;

// the scenario walked in the window from its briefing to its end screen
test::Walk walk(const std::string& name, bool careful) {
  const AppPaths paths = findAppPaths();
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_walk_" + name);
  fs::remove_all(dir);
  AppOptions options;
  options.scenario_path = paths.scenarios + "/" + name + ".toml";
  options.report_dir = (dir / (careful ? "careful" : "careless")).string();
  options.width = 960;
  options.height = 540;
  options.mute = true;
  options.quiet = true;
  test::Walk out;
  auto made = TrainingSession::create(options, paths);
  EXPECT_TRUE(made.ok()) << made.describeErrors();
  if (!made) return out;
  TrainingSession& s = *made.value();
  Result<std::vector<PlanLeg>> legs =
      readPlan(std::string(RCVSIM_SOURCE_DIR) + "/tests/scenario/plans/" + name + ".toml");
  EXPECT_TRUE(legs.ok()) << legs.describeErrors();
  if (!legs) return out;
  PlanDriver plan(legs.value());
  tap(SDL_SCANCODE_RETURN);  // the briefing read, the run starts
  framesUntil(
      s, [&] { return s.phase() == SessionPhase::Driving; }, 5);
  test::driveToTheEnd(s, plan, careful);
  out.result = s.attempt().resultName();
  out.score = s.attempt().assessment().total;
  out.time_s = s.simulation().time();
  out.tally = s.attempt().tally();
  s.finish(paths);
  std::printf("walk %-20s %-9s %-9s score %5.1f in %6.1f s, impacts %d, resets %d\n", name.c_str(),
              careful ? "careful" : "careless", out.result.c_str(), out.score, out.time_s,
              out.tally.impacts, out.tally.resets);
  return out;
}

class KeyboardWalk : public testing::TestWithParam<std::string> {};

TEST_P(KeyboardWalk, ACarefulFirstTimerPasses) {
  const test::Walk careful = walk(GetParam(), true);
  EXPECT_EQ(careful.result, "success");
}

TEST_P(KeyboardWalk, ACarelessOneFails) {
  const test::Walk careless = walk(GetParam(), false);
  EXPECT_NE(careless.result, "success");
  EXPECT_FALSE(careless.result.empty());
}

INSTANTIATE_TEST_SUITE_P(Shipped, KeyboardWalk,
                         testing::Values("training_yard", "rubble_field", "breach",
                                         "breach_single_feed", "tow_and_recover",
                                         "casualty_evacuation", "long_approach"),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace rcvsim
