// The assessment on built situations whose answer is known: a camera held for 3 s, a band left
// for exactly 2 s, a lane left at a known place, collisions merged or counted apart, an abort,
// and the scores criteria give.
#include <gtest/gtest.h>

#include <string>

#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/assessment.h"
#include "rcvsim/sim/simulation.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

struct Trial {
  Scenario scenario;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<Assessor> assessor;
};

// a level field, the vehicle at the origin facing +x, and `rest`
Trial runOf(const std::string& rest) {
  Trial run;
  std::optional<Scenario> scenario = test::levelFieldScenario(rest, "time_limit_s = 120\n");
  if (!scenario) return run;
  run.scenario = std::move(*scenario);
  run.sim = test::buildSimulation(run.scenario);
  if (run.sim) run.assessor = std::make_unique<Assessor>(run.sim->def(), run.scenario.criteria);
  return run;
}

// steps for `seconds` with `control` and `view` on the main screen
void drive(Trial& run, const ControlFrame& control, double seconds, int view = 2) {
  const uint64_t steps = uint64_t(std::llround(seconds / run.sim->stepSeconds()));
  for (uint64_t i = 0; i < steps; ++i) {
    run.sim->step(control);
    run.assessor->observe(*run.sim, control, view);
  }
}

const CriterionResult& criterion(const Assessment& a, Metric metric) {
  for (const CriterionResult& r : a.criteria)
    if (r.def.metric == metric) return r;
  ADD_FAILURE() << "no criterion on " << metricName(metric);
  return a.criteria.front();
}

TEST(Assessment, ACameraHeldForThreeSecondsIsThreeSecondsOnIt) {
  Trial run = runOf(R"(
[[criteria]]
metric = "camera_time_s"
view = "rear_left"
success = 3
acceptable = 1
)");
  ASSERT_TRUE(run.sim);
  drive(run, ControlFrame{}, 1.0, 2);
  drive(run, ControlFrame{}, 3.0, 0);  // rear left
  drive(run, ControlFrame{}, 1.0, 2);
  const Assessment a = run.assessor->assess(*run.sim);
  const double step = run.sim->stepSeconds();
  EXPECT_NEAR(a.metrics.camera_time_s[0], 3.0, step / 2);
  EXPECT_NEAR(a.metrics.camera_time_s[2], 2.0, step / 2);
  EXPECT_EQ(a.metrics.camera_switches, 2);
  EXPECT_NEAR(criterion(a, Metric::CameraTimeS).actual, 3.0, step / 2);
  EXPECT_NEAR(criterion(a, Metric::CameraTimeS).score, 100.0, 0.1);
}

TEST(Assessment, ABandLeftForTwoSecondsCountsTwoSecondsAndItsDeduction) {
  Trial run = runOf(R"(
[[criteria]]
metric = "speed_mps"
band = { min = 0.5, max = 5.0 }
deduction = 10
)");
  ASSERT_TRUE(run.sim);
  drive(run, ControlFrame{}, 2.0);  // standing: below the band the whole time
  const Assessment a = run.assessor->assess(*run.sim);
  const double step = run.sim->stepSeconds();
  EXPECT_NEAR(a.criteria[0].actual, 2.0, step / 2);
  EXPECT_NEAR(a.criteria[0].score, 80.0, 10 * step);
}

TEST(Assessment, ABandWithAZoneCountsOnlyInsideIt) {
  Trial run = runOf(R"(
[[criteria]]
metric = "speed_mps"
band = { min = 0.5, max = 5.0 }
zone = { x = 0.0, y = 0.0, radius = 3.0 }

[[criteria]]
metric = "speed_mps"
band = { min = 0.5, max = 5.0 }
zone = { x = 20.0, y = 20.0, radius = 3.0 }
)");
  ASSERT_TRUE(run.sim);
  drive(run, ControlFrame{}, 2.0);  // standing in the first zone, far from the second
  const Assessment a = run.assessor->assess(*run.sim);
  EXPECT_NEAR(a.criteria[0].actual, 2.0, run.sim->stepSeconds() / 2);
  EXPECT_DOUBLE_EQ(a.criteria[1].actual, 0.0);
}

TEST(Assessment, ALaneLeftAtItsCornerIsMeasuredFromItsEdge) {
  // the lane runs 6 m along x, then turns north; the vehicle goes straight on
  Trial run = runOf(R"(
[[objectives]]
kind = "keep_in_lane"
lane = { points = [[0, 0], [6, 0], [6, 20]], width = 2.0 }
grace_s = 60
)");
  ASSERT_TRUE(run.sim);
  drive(run, test::throttleFrame(1.0), 8.0);
  const double x = run.sim->snapshot().vehicle.chassis.position.x();
  ASSERT_GT(x, 9.0);
  const Assessment a = run.assessor->assess(*run.sim);
  // farthest out at the end: beyond the turn by x - 6, less the half width
  EXPECT_NEAR(a.metrics.lane_deviation_m, x - 6.0 - 1.0, 0.15);
}

TEST(Assessment, ATestLaneIsScoredOnItsRepetitionsAndFaults) {
  Trial run = runOf(R"(
[[objectives]]
kind = "repeat_lane"
repetitions = 4
lane = { points = [[0, 0], [8, 0]], width = 4.0 }
)");
  ASSERT_TRUE(run.sim);
  drive(run, test::throttleFrame(1.0), 6.0);  // out to the end, not back
  const Assessment a = run.assessor->assess(*run.sim);
  EXPECT_EQ(criterion(a, Metric::Repetitions).def.success, 4);
  EXPECT_EQ(criterion(a, Metric::Repetitions).actual, 0);
  EXPECT_EQ(criterion(a, Metric::Repetitions).score, 0) << "none of the four: no marks";
  EXPECT_EQ(criterion(a, Metric::RepetitionFaults).actual, 0);
  // with no clean repetition its mean time is the whole run's
  EXPECT_DOUBLE_EQ(a.metrics.repetition_time_s, run.sim->time());
}

// a clean 3 of 3 on hurdle_10 scored 82.3: its own hurdle counted as an impact
TEST(Assessment, ALanesOwnObstaclesAreNoImpacts) {
  Trial run = runOf(R"(
[[obstacles]]
kind = "block"
name = "hurdle"
x = 4.0
y = 0.0
size = [0.5, 4.0, 1.5]

[[objectives]]
kind = "repeat_lane"
repetitions = 1
lane = { points = [[0, 0], [8, 0]], width = 4.0 }
)");
  ASSERT_TRUE(run.sim);
  drive(run, test::throttleFrame(1.0), 4.0);  // into the lane's block
  Assessment a = run.assessor->assess(*run.sim);
  EXPECT_TRUE(a.metrics.collisions.empty()) << a.metrics.collisions.front().target;
  EXPECT_GE(a.metrics.apparatus_contacts, 1);
  EXPECT_EQ(criterion(a, Metric::Impacts).score, 100);
  EXPECT_EQ(a.tally.impacts, 0);
}

constexpr const char* kWallAhead = R"(
[[obstacles]]
kind = "block"
name = "wall"
tags = ["hazard"]
x = 4.0
y = 0.0
size = [0.5, 4.0, 1.5]
)";

TEST(Assessment, PushingOnAWallIsOneCollisionAndHittingItAgainLaterIsTwo) {
  Trial run = runOf(std::string(kWallAhead) + R"(
[[criteria]]
metric = "hazard_contacts"
tag = "hazard"
success = 0
acceptable = 2
)");
  ASSERT_TRUE(run.sim);
  drive(run, test::throttleFrame(1.0), 4.0);  // into the wall and on against it
  // back off a little and knock it again, within the merge window's 5 s and 5 m
  drive(run, test::throttleFrame(-1.0), 0.5);
  drive(run, test::throttleFrame(1.0), 1.5);
  Assessment a = run.assessor->assess(*run.sim);
  ASSERT_EQ(a.metrics.collisions.size(), 1u) << "one collision however long it pushes";
  EXPECT_EQ(a.metrics.collisions[0].target, "wall");
  // the collision is as hard as its hardest impact, and banded by it
  double hardest = 0;
  int impacts = 0;
  for (const Event& e : a.events)
    if (const auto* hit = e.get<ImpactData>()) hardest = std::max(hardest, hit->impulse), ++impacts;
  EXPECT_GT(impacts, 1) << "several impacts merged into the one collision";
  EXPECT_DOUBLE_EQ(a.metrics.collisions[0].impulse, hardest);
  EXPECT_EQ(a.metrics.severe, hardest >= 4000 ? 1 : 0);
  EXPECT_EQ(a.metrics.moderate, hardest >= 1500 && hardest < 4000 ? 1 : 0);
  EXPECT_EQ(a.metrics.light + a.metrics.moderate + a.metrics.severe, 1);
  // back off for longer than the merge window, then hit it again
  drive(run, test::throttleFrame(-1.0), 3.0);
  drive(run, ControlFrame{}, 3.0);
  drive(run, test::throttleFrame(1.0), 5.0);
  a = run.assessor->assess(*run.sim);
  EXPECT_EQ(a.metrics.collisions.size(), 2u);
  EXPECT_DOUBLE_EQ(criterion(a, Metric::HazardContacts).actual, 2.0);
  EXPECT_DOUBLE_EQ(criterion(a, Metric::HazardContacts).score, 50.0);
}

TEST(Assessment, ACriterionsAbortValueEndsTheRun) {
  Trial run = runOf(std::string(kWallAhead) + R"(
[[criteria]]
metric = "impacts"
success = 0
acceptable = 3
abort = 1
)");
  ASSERT_TRUE(run.sim);
  drive(run, test::throttleFrame(1.0), 1.0);
  EXPECT_EQ(run.assessor->aborted(), nullptr) << "not there yet";
  drive(run, test::throttleFrame(1.0), 3.0);
  ASSERT_NE(run.assessor->aborted(), nullptr);
  EXPECT_EQ(run.assessor->aborted()->metric, Metric::Impacts);
  EXPECT_FALSE(run.assessor->assess(*run.sim).abort.empty());
}

TEST(Assessment, WithoutCriteriaTheDefaultsFitWhatTheScenarioAsks) {
  Trial run = runOf(R"(
[[objectives]]
kind = "reach_zone"
zone = { x = 10.0, y = 0.0, radius = 2.0 }
)");
  ASSERT_TRUE(run.sim);
  drive(run, test::throttleFrame(1.0), 8.0);
  const Assessment a = run.assessor->assess(*run.sim);
  EXPECT_EQ(run.sim->runState(), RunState::Success);
  EXPECT_DOUBLE_EQ(criterion(a, Metric::ObjectivesMetPct).score, 100.0);
  EXPECT_DOUBLE_EQ(criterion(a, Metric::Impacts).actual, 0.0);
  // no camera switch at all: the camera sub-score shows it
  ASSERT_TRUE(a.skills[size_t(Skill::Camera)]);
  EXPECT_LT(*a.skills[size_t(Skill::Camera)], 50.0);
  EXPECT_GT(a.total, 70.0);
  EXPECT_EQ(a.lines.size(), a.criteria.size());
}

TEST(Assessment, ARunThatDidNotSucceedIsWorthTheShareOfTheJobItDid) {
  Trial run = runOf(R"(
[[objectives]]
kind = "reach_zone"
zone = { x = 10.0, y = 0.0, radius = 2.0 }
)");
  ASSERT_TRUE(run.sim);
  drive(run, ControlFrame{}, 3.0);  // safe, and useless
  const Assessment a = run.assessor->assess(*run.sim);
  EXPECT_EQ(run.sim->runState(), RunState::Running);
  ASSERT_TRUE(a.skills[size_t(Skill::Safety)]);
  EXPECT_DOUBLE_EQ(*a.skills[size_t(Skill::Safety)], 100.0);
  EXPECT_DOUBLE_EQ(a.total, 0.0);
  EXPECT_NE(a.lines.back().find("did not succeed"), std::string::npos);
}

TEST(Assessment, ScoresRunFromSuccessThroughAcceptableToNothing) {
  CriterionDef lower;
  lower.metric = Metric::Impacts;
  lower.success = 0;
  lower.acceptable = 2;
  EXPECT_DOUBLE_EQ(scoreOf(lower, 0), 100);
  EXPECT_DOUBLE_EQ(scoreOf(lower, 1), 75);
  EXPECT_DOUBLE_EQ(scoreOf(lower, 2), 50);
  EXPECT_DOUBLE_EQ(scoreOf(lower, 4), 0);
  EXPECT_DOUBLE_EQ(scoreOf(lower, 9), 0);
  CriterionDef higher;
  higher.metric = Metric::ObjectivesMetPct;
  higher.success = 100;
  higher.acceptable = 50;
  EXPECT_DOUBLE_EQ(scoreOf(higher, 100), 100);
  EXPECT_DOUBLE_EQ(scoreOf(higher, 75), 75);
  EXPECT_DOUBLE_EQ(scoreOf(higher, 0), 0);
  CriterionDef deduct = lower;
  deduct.acceptable.reset();
  deduct.deduction = 15;
  EXPECT_DOUBLE_EQ(scoreOf(deduct, 2), 70);
  EXPECT_DOUBLE_EQ(scoreOf(deduct, 7), 0);
}

// a digital link whose planned dropout makes the failsafe set and release its brake
Trial linkedRun() {
  Trial run;
  std::optional<Scenario> scenario = test::levelFieldScenario(
      "[[faults]]\nat_s = 1.0\nkind = \"dropout\"\nduration_s = 1.0\n",
      "time_limit_s = 120\n[link]\nkind = \"digital\"\nlatency_ms = 100\njitter_ms = 0\n"
      "station = [-40.0, 0.0, 3.0]\n");
  if (!scenario) return run;
  run.scenario = std::move(*scenario);
  run.sim = test::buildSimulation(run.scenario);
  if (run.sim) run.assessor = std::make_unique<Assessor>(run.sim->def(), run.scenario.criteria);
  return run;
}

TEST(Assessment, ScoresOnlyWhatTheTraineeDid) {
  Trial run = linkedRun();
  ASSERT_TRUE(run.sim);
  ControlFrame brake;
  brake.handbrake = true;
  drive(run, ControlFrame{}, 3.0);  // the failsafe sets its brake in the dropout and lets go
  drive(run, brake, 0.5);           // the trainee's own
  drive(run, ControlFrame{}, 0.5);
  const Assessment a = run.assessor->assess(*run.sim);
  int failsafe_brakes = 0;
  for (const Event& e : a.events)
    failsafe_brakes += e.kind() == EventKind::HandbrakeChanged && e.source == EventSource::Failsafe;
  EXPECT_EQ(failsafe_brakes, 2) << "the failsafe's brake is in the record";
  EXPECT_EQ(a.metrics.handbrake_uses, 1) << "but only the trainee's counts";
  EXPECT_EQ(a.metrics.gear_changes, 0);
}

}  // namespace
}  // namespace rcvsim
