// The spawn: the vehicle starts on the ground's slope under its road wheels, every wheel clear
// of the ground, and stays out of it. It used to start upright with its uphill wheels' centres
// under a slope of 15 degrees or more, and the two-sided sphere-triangle contact pushed them
// further in: buried up to 0.6 m, with a chatter of +-2.5 m/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "rcvsim/world/terrain.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

struct Settling {
  double deepest_m = -1e9;       ///< the deepest any wheel's sphere reached into the ground (m)
  double lowest_centre_m = 1e9;  ///< the lowest any wheel's centre was above the ground (m)
  double landing_jolt = 0;       ///< the largest change of the chassis' velocity in a step (m/s)
  double worst_jolt = 0;         ///< the same once it has landed, from 0.1 s on
};

// Holds the vehicle on the handbrake for its first second, measuring each wheel against the
// ground straight under its centre and along the slope's normal, whose height is `normal_z` (the
// cosine of the slope). A second: on the shipped side slopes a vehicle sliding beyond its grip
// leaves the 8.5 m wide lane after 1.6 s.
Settling settle(Simulation& sim, double normal_z) {
  std::vector<double> radii;
  for (const WheelPlace& w : sim.vehicle().settings().wheelPlaces()) radii.push_back(w.radius);
  ControlFrame hold;
  hold.handbrake = true;
  Settling s;
  Vec3 before = sim.vehicle().velocity();
  while (sim.time() < 1.0) {
    sim.step(hold);
    const std::vector<Pose> wheels = sim.vehicle().wheelPoses();
    for (size_t i = 0; i < wheels.size(); ++i) {
      const Vec3& c = wheels[i].position;
      const double above = c.z() - sim.terrain().heightAt(c.x(), c.y());
      s.lowest_centre_m = std::min(s.lowest_centre_m, above);
      s.deepest_m = std::max(s.deepest_m, radii[i] - above * normal_z);
    }
    const double jolt = (sim.vehicle().velocity() - before).norm();
    s.landing_jolt = std::max(s.landing_jolt, jolt);
    if (sim.time() > 0.1) s.worst_jolt = std::max(s.worst_jolt, jolt);
    before = sim.vehicle().velocity();
  }
  return s;
}

// No wheel under the ground, none sunk in by more than the rubber would give, and no chatter: the
// landing from the spawn's centimetre is the jolt of a centimetre's drop (0.44 m/s; 0.51 on flat
// ground, where every wheel lands at once), and after it no step changes the chassis' velocity by
// 0.2 m/s (the burial's chatter was 1.5 to 7 m/s a step).
void expectClear(const Settling& s) {
  EXPECT_GT(s.lowest_centre_m, 0.0);
  EXPECT_LT(s.deepest_m, 0.03);
  EXPECT_LT(s.landing_jolt, 0.6);
  EXPECT_LT(s.worst_jolt, 0.2);
}

// Up and down a slope and across it, 0 to 35 degrees, on the handbrake (beyond the tracks' grip
// it slides, as it should).
TEST(Spawn, OnSlopesOfUpToThirtyFiveDegreesEveryWheelStaysAboveTheGround) {
  for (const double slope : {0.0, 10.0, 20.0, 30.0, 35.0})
    for (const double yaw : {0.0, 90.0, 180.0}) {
      SimulationDef def;
      def.spawn.orientation = Quat(Eigen::AngleAxisd(yaw * M_PI / 180, Vec3::UnitZ()));
      const auto made = test::buildSimulation(def, makeSlopeTerrain(121, 121, 0.5, slope));
      ASSERT_TRUE(made);
      SCOPED_TRACE(testing::Message() << slope << " degrees, heading " << yaw);
      expectClear(settle(*made, std::cos(slope * M_PI / 180)));
    }
}

// The shipped side-slope lanes spawn across their slope: the same holds there.
TEST(Spawn, TheSideSlopeLanesStartClearOfTheGround) {
  for (const auto& [lane, slope] : {std::pair{"side_slope_20", 20.0}, {"side_slope_30", 30.0}}) {
    Result<Scenario> scenario =
        loadScenario(std::string(RCVSIM_SOURCE_DIR) + "/scenarios/proving_ground/" + lane + ".toml",
                     std::string(RCVSIM_SOURCE_DIR) + "/assets");
    ASSERT_TRUE(scenario.ok()) << scenario.describeErrors();
    const auto made = test::buildSimulation(scenario.value());
    ASSERT_TRUE(made);
    SCOPED_TRACE(lane);
    expectClear(settle(*made, std::cos(slope * M_PI / 180)));
  }
}

}  // namespace
}  // namespace rcvsim
