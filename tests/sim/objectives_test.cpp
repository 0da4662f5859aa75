// Objectives as REFERENCE.md defines them, in built situations whose answer is known: scenario
// text through the loader, then the real simulation driven with plain control frames.
#include <gtest/gtest.h>

#include <string>

#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/objective_tracker.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

// a level field, the vehicle at the origin facing +x, and `rest` (props, objectives)
std::unique_ptr<Simulation> simulationOf(const std::string& rest, double step_hz = 0) {
  std::string head = "time_limit_s = 60\n";
  if (step_hz > 0) head += "step_hz = " + std::to_string(step_hz) + "\n";
  const std::optional<Scenario> scenario = test::levelFieldScenario(rest, head);
  return scenario ? test::buildSimulation(*scenario) : nullptr;
}

ControlFrame forward(double throttle = 1.0) {
  return test::throttleFrame(throttle);
}

// steps with `control` for `seconds` or until the run ends
void drive(Simulation& sim, const ControlFrame& control, double seconds) {
  const double until = sim.time() + seconds;
  while (sim.time() < until && sim.runState() == RunState::Running) sim.step(control);
}

ObjectiveState stateOf(const Simulation& sim, size_t i) {
  return sim.snapshot().objectives.at(i).state;
}

constexpr const char* kStretcherInTheZone = R"(
[[props]]
name = "stretcher"
kind = "stretcher"
x = 3.2
y = 0.0
carryable = true

[[objectives]]
kind = "carry_into_zone"
target = "stretcher"
zone = { x = 3.2, y = 0.0, radius = 4.5 }
)";

TEST(Objectives, AStretcherLyingInTheZoneDoesNotCountUntilItIsCarried) {
  auto sim = simulationOf(kStretcherInTheZone);
  ASSERT_TRUE(sim);
  drive(*sim, ControlFrame{}, 2.0);
  EXPECT_EQ(sim->runState(), RunState::Running);
  EXPECT_NE(stateOf(*sim, 0), ObjectiveState::Done) << "never carried, only placed there";

  // drive up to it and pick it up: on the deck, still inside the (wide) zone, it counts
  drive(*sim, forward(), 1.2);
  drive(*sim, ControlFrame{}, 1.0);
  ASSERT_TRUE(sim->snapshot().hold.carry_in_reach.valid());
  // the hold on its own is the snapshot's
  EXPECT_EQ(sim->hold().carry_in_reach, sim->snapshot().hold.carry_in_reach);
  EXPECT_FALSE(sim->hold().carried.valid());
  ControlFrame carry;
  carry.buttons = kButtonCarry;
  sim->step(carry);
  drive(*sim, ControlFrame{}, 0.5);
  EXPECT_EQ(sim->hold().carried, sim->snapshot().hold.carried);
  EXPECT_TRUE(sim->hold().carried.valid());
  EXPECT_EQ(stateOf(*sim, 0), ObjectiveState::Done);
  EXPECT_EQ(sim->runState(), RunState::Success);
}

constexpr const char* kWallAndBarrel = R"(
[[obstacles]]
kind = "block"
x = 4.5
y = 0.0
size = [0.4, 4.0, 1.5]

[[props]]
name = "barrel"
kind = "barrel"
x = 0.0
y = 8.0

[[objectives]]
kind = "avoid_hit"

[[objectives]]
kind = "reach_zone"
zone = { x = 30.0, y = 30.0, radius = 2.0 }
)";

TEST(Objectives, AvoidHitWithoutATargetMeansThePropsNotTheObstacles) {
  auto sim = simulationOf(kWallAndBarrel);
  ASSERT_TRUE(sim);
  drive(*sim, forward(), 6.0);  // into the wall and against it
  EXPECT_LT(sim->snapshot().vehicle.chassis.position.x(), 4.5) << "the wall stopped it";
  EXPECT_EQ(sim->runState(), RunState::Running);
  EXPECT_EQ(stateOf(*sim, 0), ObjectiveState::Pending);
}

TEST(Objectives, AvoidHitWithoutATargetFailsOnAnyProp) {
  auto sim = simulationOf(R"(
[[props]]
name = "crate"
kind = "crate"
x = 4.0
y = 0.0
mass = 40

[[objectives]]
kind = "avoid_hit"

[[objectives]]
kind = "reach_zone"
zone = { x = 30.0, y = 30.0, radius = 2.0 }
)");
  ASSERT_TRUE(sim);
  drive(*sim, forward(), 6.0);
  EXPECT_EQ(stateOf(*sim, 0), ObjectiveState::Failed);
  EXPECT_EQ(sim->runState(), RunState::Failure);
}

TEST(Objectives, TheScenariosStepRateIsTheSimulations) {
  auto sim = simulationOf("", 120);
  ASSERT_TRUE(sim);
  EXPECT_DOUBLE_EQ(sim->stepSeconds(), 1.0 / 120);
  sim->step(ControlFrame{});
  EXPECT_DOUBLE_EQ(sim->time(), 1.0 / 120);
}

// a speed limit, and a goal too far to end the run
std::string speedLimit(double speed) {
  return "[[objectives]]\nkind = \"max_speed\"\nspeed = " + std::to_string(speed) +
         "\n\n[[objectives]]\nkind = \"reach_zone\"\nzone = { x = 25.0, y = 25.0, radius = 2.0 }\n";
}

TEST(Objectives, SpeedLimitsFitTheGearsTopSpeeds) {
  ControlFrame crawl = forward();
  crawl.gear = Gear::Low;
  // a walk (1.2 m/s): the low gear (about 0.7 m/s) keeps to it at full throttle, the normal
  // gear (about 1.6 m/s) does not
  auto low = simulationOf(speedLimit(1.2));
  ASSERT_TRUE(low);
  drive(*low, crawl, 10.0);
  EXPECT_EQ(stateOf(*low, 0), ObjectiveState::Pending);
  auto normal = simulationOf(speedLimit(1.2));
  ASSERT_TRUE(normal);
  drive(*normal, forward(), 10.0);
  EXPECT_EQ(stateOf(*normal, 0), ObjectiveState::Failed);
  // no jolt at the start overshoots the top speed: just above it is never broken
  auto top = simulationOf(speedLimit(1.75));
  ASSERT_TRUE(top);
  drive(*top, forward(), 10.0);
  EXPECT_EQ(stateOf(*top, 0), ObjectiveState::Pending);
  EXPECT_GT(top->snapshot().vehicle.ground_speed, 1.4) << "it drove at its top speed";
}

TEST(Objectives, AGoalAfterAnotherWaitsForItAndAStopNeedsItsHold) {
  auto sim = simulationOf(R"(
[[objectives]]
kind = "stop_in_zone"
name = "first"
zone = { x = 8.0, y = 0.0, radius = 1.5 }
hold_s = 2.0

[[objectives]]
kind = "reach_zone"
after = "first"
zone = { x = 3.0, y = 0.0, radius = 1.5 }
)");
  ASSERT_TRUE(sim);
  // through the second zone on the way to the first: it is not its turn yet
  drive(*sim, forward(), 2.5);
  EXPECT_NE(stateOf(*sim, 1), ObjectiveState::Done);
  while (sim->snapshot().vehicle.chassis.position.x() < 7.8) sim->step(forward());
  ControlFrame stop;
  stop.handbrake = true;
  drive(*sim, stop, 1.0);
  EXPECT_NE(stateOf(*sim, 0), ObjectiveState::Done) << "held for less than 2 s";
  drive(*sim, stop, 2.0);
  EXPECT_EQ(stateOf(*sim, 0), ObjectiveState::Done);
  EXPECT_EQ(sim->runState(), RunState::Running);
}

// a straight test lane 8 m east from the spawn: its start and end are within 2 m of its ends
constexpr const char* kTestLane = R"(
[[objectives]]
kind = "repeat_lane"
repetitions = 2
grace_s = 0.5
lane = { points = [[0, 0], [8, 0]], width = 4.0 }
)";

// drives forward (or in reverse) until the chassis is past `x` (or before it)
void driveTo(Simulation& sim, double x, double throttle) {
  const double until = sim.time() + 30;
  auto there = [&] {
    const double at = sim.vehicle().chassisPose().position.x();
    return throttle > 0 ? at > x : at < x;
  };
  while (!there() && sim.time() < until && sim.runState() == RunState::Running)
    sim.step(forward(throttle));
  drive(sim, ControlFrame{}, 1.0);  // and stop
}

TEST(Objectives, ARepeatedLaneCountsEachRunOutAndBackWithItsTime) {
  auto sim = simulationOf(kTestLane);
  ASSERT_TRUE(sim);
  driveTo(*sim, 6.5, 1.0);  // at the end: within 2 m of (8, 0)
  EXPECT_EQ(sim->snapshot().objectives[0].repetitions, 0) << "out, not back yet";
  driveTo(*sim, 1.5, -1.0);  // back at the start
  const ObjectiveSnapshot one = sim->snapshot().objectives[0];
  EXPECT_EQ(one.repetitions, 1);
  EXPECT_EQ(one.repetition_faults, 0);
  // from leaving the start (x > 2) to coming back into it, the stops at either end included
  EXPECT_GT(one.repetition_time_s, 2 * 4.5 / 1.6);
  EXPECT_LT(one.repetition_time_s, sim->time());
  EXPECT_NE(one.description.find("1 of 2, 0 faults"), std::string::npos) << one.description;
  EXPECT_EQ(sim->runState(), RunState::Running);
  driveTo(*sim, 6.5, 1.0);
  driveTo(*sim, 1.5, -1.0);
  EXPECT_EQ(sim->snapshot().objectives[0].repetitions, 2);
  EXPECT_EQ(stateOf(*sim, 0), ObjectiveState::Done);
  EXPECT_EQ(sim->runState(), RunState::Success);
}

TEST(Objectives, AResetVoidsTheRepetitionAndTheNextStartsFromTheStart) {
  auto sim = simulationOf(kTestLane);
  ASSERT_TRUE(sim);
  driveTo(*sim, 4.0, 1.0);
  ControlFrame reset;
  reset.buttons = kButtonResetVehicle;
  sim->step(reset);
  drive(*sim, ControlFrame{}, 0.5);
  EXPECT_EQ(sim->snapshot().objectives[0].repetition_faults, 1);
  // on from where it was put back, to the end and back: the start was not left afresh
  driveTo(*sim, 6.5, 1.0);
  driveTo(*sim, 1.5, -1.0);
  EXPECT_EQ(sim->snapshot().objectives[0].repetitions, 0);
  // from the start, a clean one
  driveTo(*sim, 6.5, 1.0);
  driveTo(*sim, 1.5, -1.0);
  const ObjectiveSnapshot after = sim->snapshot().objectives[0];
  EXPECT_EQ(after.repetitions, 1);
  EXPECT_EQ(after.repetition_faults, 1);
}

TEST(Objectives, OutsideTheLaneLongerThanItsGraceIsAFault) {
  auto sim = simulationOf(kTestLane);
  ASSERT_TRUE(sim);
  driveTo(*sim, 3.0, 1.0);
  ControlFrame turn = forward(1.0);
  turn.steering = -1.0f;  // hard left, out of the 4 m lane (clear of its end)
  drive(*sim, turn, 6.0);
  EXPECT_GT(sim->snapshot().vehicle.chassis.position.y(), 2.0);
  const ObjectiveSnapshot s = sim->snapshot().objectives[0];
  EXPECT_EQ(s.repetition_faults, 1);
  EXPECT_EQ(s.repetitions, 0);
}

// A vehicle on its roof has tipped over: the repetition under way is void. The tilt read level
// upside down, so a rig that rolled onto its roof in a lane drove on without a fault.
TEST(Objectives, AVehicleOnItsRoofVoidsTheRepetition) {
  const std::optional<Scenario> scenario = test::levelFieldScenario(kTestLane);
  ASSERT_TRUE(scenario);
  ObjectiveTracker tracker(scenario->sim);
  std::vector<Event> events;
  const std::vector<PropState> no_props;
  const std::vector<Vec3> no_positions;
  const std::vector<bool> no_obstacles;
  ObjectiveInputs in;
  in.dt = 0.1;
  in.props = &no_props;
  in.prop_positions = &no_positions;
  in.obstacle_touched = &no_obstacles;
  auto at = [&](double x, const Quat& orientation) {
    in.time += in.dt;
    in.chassis.position = Vec3(x, 0, 0);
    in.chassis.orientation = orientation;
    tracker.update(in, events);
    return tracker.snapshots(in)[0];
  };
  at(0.0, Quat::Identity());  // at the start
  EXPECT_EQ(at(3.0, Quat::Identity()).repetition_faults, 0) << "under way, upright";
  const Quat roof(Eigen::AngleAxisd(M_PI, Vec3::UnitX()));
  EXPECT_EQ(at(3.1, roof).repetition_faults, 1);
}

TEST(Objectives, AOneWayLaneCountsOnReachingItsEnd) {
  auto sim = simulationOf(R"(
[[objectives]]
kind = "repeat_lane"
repetitions = 1
out_and_back = false
lane = { points = [[0, 0], [8, 0]], width = 4.0 }
)");
  ASSERT_TRUE(sim);
  driveTo(*sim, 6.5, 1.0);
  EXPECT_EQ(sim->snapshot().objectives[0].repetitions, 1);
  EXPECT_EQ(sim->runState(), RunState::Success);
}

}  // namespace
}  // namespace rcvsim
