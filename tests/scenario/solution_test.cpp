// Each shipped scenario can be won by a scripted run and is not won by doing nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "rcvsim/core/event.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "solution_hashes.h"

namespace rcvsim {
namespace {

const std::string kSource = RCVSIM_SOURCE_DIR;
const std::string kAssets = kSource + "/assets";

struct RunResult {
  RunState state = RunState::Running;
  double time = 0.0;
  uint64_t hash = 0;  ///< the state hash at the end
  std::string log;    ///< every event, one a line, and the final pose
};

/// Drives the simulation until the run ends or the time limit (plus a second) passes.
RunResult drive(const SimulationDef& def, Autopilot& autopilot) {
  RunResult result;
  auto created = Simulation::create(def);
  if (!created) {
    result.log = "simulation not created: " + created.describeErrors();
    return result;
  }
  Simulation& sim = *created.value();
  std::ostringstream log;
  const double end = def.time_limit_s + 1.0;
  while (sim.runState() == RunState::Running && sim.time() < end) {
    sim.step(autopilot.next(sim.time()));
    for (const Event& e : sim.events())
      log << e.time << " s  " << eventKindName(e.kind()) << ": " << describeEvent(e, def) << "\n";
  }
  const Pose pose = sim.vehicle().chassisPose();
  log << "end at " << sim.time() << " s: " << runStateName(sim.runState()) << ", chassis at ("
      << pose.position.x() << ", " << pose.position.y() << "), yaw "
      << pose.yaw() * 180 / 3.14159265358979 << " deg\n";
  result.state = sim.runState();
  result.time = sim.time();
  result.hash = sim.stateHash();
  result.log = log.str();
  return result;
}

class ScenarioSolution : public ::testing::TestWithParam<std::string> {};
class ScenarioIdle : public ::testing::TestWithParam<std::string> {};

TEST_P(ScenarioSolution, ScriptedRunMeetsTheObjectives) {
  const std::string name = GetParam();
  auto scenario = loadScenario(kSource + "/scenarios/" + name + ".toml", kAssets);
  ASSERT_TRUE(scenario) << scenario.describeErrors();
  auto script = ScriptedAutopilot::load(kSource + "/tests/scenario/solutions/" + name + ".toml");
  ASSERT_TRUE(script) << script.describeErrors();
  const RunResult run = drive(scenario->sim, script.value());
  SCOPED_TRACE(run.log);
  EXPECT_EQ(runStateName(run.state), std::string("success"));
  // bit for bit the run it was recorded as: any change to what the simulation does shows here
  EXPECT_EQ(hashToHex(run.hash), test::expectedSolutionHash(kSource, name));
}

TEST_P(ScenarioIdle, IdleRunDoesNotSucceed) {
  const std::string name = GetParam();
  auto scenario = loadScenario(kSource + "/scenarios/" + name + ".toml", kAssets);
  ASSERT_TRUE(scenario) << scenario.describeErrors();
  // Standing still meets no goal however long it waits, so the scenarios' own limits
  // (10-20 min) would only make the test slow; 10 s shows the same.
  scenario->sim.time_limit_s = 10.0;
  IdleAutopilot idle;
  const RunResult run = drive(scenario->sim, idle);
  SCOPED_TRACE(run.log);
  EXPECT_NE(run.state, RunState::Running);
  EXPECT_NE(run.state, RunState::Success);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ScenarioSolution,
                         ::testing::Values("training_yard", "rubble_field", "breach",
                                           "tow_and_recover", "casualty_evacuation",
                                           "long_approach", "breach_single_feed"));
INSTANTIATE_TEST_SUITE_P(Shipped, ScenarioIdle,
                         ::testing::Values("training_yard", "rubble_field", "breach",
                                           "tow_and_recover", "casualty_evacuation",
                                           "long_approach", "breach_single_feed"));

}  // namespace
}  // namespace rcvsim
