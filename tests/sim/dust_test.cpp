#include <gtest/gtest.h>

#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

SimulationDef flatYard() {
  SimulationDef def;
  def.world.terrain.procedural.amplitude = 0;
  return def;
}

uint64_t emittedIn(double seconds, float throttle) {
  SimulationDef def = flatYard();
  const std::unique_ptr<Simulation> made =
      test::buildSimulation(def, makeFlatTerrain(121, 41, 0.5));
  Simulation& sim = *made;
  ControlFrame control;
  control.throttle = throttle;
  while (sim.time() < seconds) sim.step(control);
  return sim.dustEmitted();
}

TEST(Dust, SpawnRateGrowsWithTrackSpeedAndIsZeroAtRest) {
  EXPECT_EQ(emittedIn(8, 0.0f), 0u);
  const uint64_t slow = emittedIn(8, 0.3f), fast = emittedIn(8, 1.0f);
  EXPECT_GT(slow, 5u);
  // about proportional to track speed: 0.48 m/s against 1.6 m/s
  EXPECT_GT(double(fast), 2.0 * double(slow));
  EXPECT_LT(double(fast), 5.0 * double(slow));
}

TEST(Dust, TintFollowsTheSurfaceUnderTheTrack) {
  SimulationDef def = flatYard();
  SurfaceLayer sand_layer = defaultSurfaceLayer(GroundKind::Sand), ash_layer = sand_layer;
  sand_layer.plants = {};  // nothing in the way of the tracks
  sand_layer.dust_colour = {0.80, 0.70, 0.50};
  ash_layer.dust_colour = {0.20, 0.20, 0.20};
  ash_layer.zone = Zone{12.0, 0.0, 4.0};
  def.surfaces = {sand_layer, ash_layer};
  const std::unique_ptr<Simulation> made =
      test::buildSimulation(def, makeFlatTerrain(121, 41, 0.5));
  Simulation& sim = *made;
  ControlFrame go;
  go.throttle = 1;
  int sand = 0, ash = 0, wrong = 0;
  while (sim.time() < 14) {
    sim.step(go);
    if (sim.stepCount() % 24) continue;
    // sprites young enough to still sit where they were thrown up
    for (const DustSnapshot& d : sim.snapshot().dust) {
      const bool over_ash = std::hypot(d.position.x() - 12.0, d.position.y()) < 3.0;
      const bool over_sand = std::hypot(d.position.x() - 12.0, d.position.y()) > 5.5;
      if (over_ash) d.colour.x() < 0.3 ? ++ash : ++wrong;
      if (over_sand && d.position.x() < 6.0) d.colour.x() > 0.7 ? ++sand : ++wrong;
    }
  }
  EXPECT_GT(sand, 0);
  EXPECT_GT(ash, 0);
  EXPECT_EQ(wrong, 0);
}

TEST(Dust, ABreakPuffsSmokeAndDisabledDustThrowsNone) {
  SimulationDef def = flatYard();
  def.dust.enabled = false;
  PropDef crate;
  crate.name = "crate";
  crate.kind = PropKind::Crate;
  crate.pose.position = Vec3(8, 0, 12);
  crate.mass_kg = 60;
  crate.breakable = Breakable{Material::Wood, 1500.0};
  def.props.push_back(crate);
  const std::unique_ptr<Simulation> made =
      test::buildSimulation(def, makeFlatTerrain(121, 41, 0.5));
  Simulation& sim = *made;
  ControlFrame go;
  go.throttle = 1;
  size_t most = 0;
  while (sim.time() < 3) {
    sim.step(go);
    most = std::max(most, sim.snapshot().dust.size());
  }
  EXPECT_TRUE(sim.prop("crate")->broken);
  EXPECT_EQ(sim.dustEmitted(), 0u) << "the tracks throw no dust when it is off";
  EXPECT_GE(most, 10u) << "the break puffs smoke";
}

}  // namespace
}  // namespace rcvsim
