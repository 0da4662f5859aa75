// Objectives as REFERENCE.md defines them, in built situations whose answer is known: scenario
// text through the loader, then the real simulation driven with plain control frames.
#include <gtest/gtest.h>

#include <string>

#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/simulation.h"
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
  ControlFrame carry;
  carry.buttons = kButtonCarry;
  sim->step(carry);
  drive(*sim, ControlFrame{}, 0.5);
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

}  // namespace
}  // namespace rcvsim
