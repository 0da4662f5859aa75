// Test helpers shared by the suites that drive whole simulations.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim::test {

/// Builds a simulation a test defines on its own ground; a def that does not build fails the
/// test where it is built.
inline std::unique_ptr<Simulation> buildSimulation(const SimulationDef& def, Heightfield terrain) {
  Result<std::unique_ptr<Simulation>> sim = Simulation::create(def, std::move(terrain));
  EXPECT_TRUE(sim.ok()) << sim.describeErrors();
  return sim ? std::move(sim).value() : nullptr;
}

/// A scenario read as an instructor writes it: a level field with the vehicle at the origin
/// facing +x, top-level keys `head` before the terrain and `rest` (props, obstacles,
/// objectives, criteria) after it. A file that does not read fails the test.
inline std::optional<Scenario> levelFieldScenario(const std::string& rest,
                                                  const std::string& head = "") {
  const std::string text = "name = \"level field\"\n" + head +
                           "[terrain.procedural]\ncolumns = 129\nrows = 129\namplitude = 0.0\n" +
                           rest;
  Result<Scenario> scenario = parseScenario(
      text, "level_field.toml", RCVSIM_SOURCE_DIR "/scenarios", RCVSIM_SOURCE_DIR "/assets");
  EXPECT_TRUE(scenario.ok()) << scenario.describeErrors();
  if (!scenario) return std::nullopt;
  return std::move(scenario).value();
}

/// Builds the simulation of a scenario; one that does not build fails the test.
inline std::unique_ptr<Simulation> buildSimulation(const Scenario& scenario) {
  Result<std::unique_ptr<Simulation>> sim = Simulation::create(scenario.sim);
  EXPECT_TRUE(sim.ok()) << sim.describeErrors();
  return sim ? std::move(sim).value() : nullptr;
}

/// Replays `recording` (its frames and the instructor's commands at their steps) through
/// `sim`, a fresh simulation of its scenario; returns the state hash it ends on.
inline uint64_t replayThrough(Simulation& sim, const Recording& recording) {
  ReplayAutopilot replay(recording);
  for (uint64_t i = 0; i < recording.frame_count; ++i) {
    const ControlFrame frame = replay.next(sim.time());
    for (const InstructorCommand& c : replay.commands()) sim.command(c);
    sim.step(frame);
  }
  return sim.stateHash();
}

/// A control frame with only the throttle set.
inline ControlFrame throttleFrame(double throttle) {
  ControlFrame c;
  c.throttle = float(throttle);
  return c;
}

}  // namespace rcvsim::test
