// Test helpers shared by the suites that drive whole simulations.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "rcvsim/sim/simulation.h"

namespace rcvsim::test {

/// Builds a simulation a test defines on its own ground; a def that does not build fails the
/// test where it is built.
inline std::unique_ptr<Simulation> buildSimulation(const SimulationDef& def, Heightfield terrain) {
  Result<std::unique_ptr<Simulation>> sim = Simulation::create(def, std::move(terrain));
  EXPECT_TRUE(sim.ok()) << sim.describeErrors();
  return sim ? std::move(sim).value() : nullptr;
}

}  // namespace rcvsim::test
