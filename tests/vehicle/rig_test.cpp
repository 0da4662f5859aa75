// Acceptance tests of the tracked-vehicle rig, through the same manoeuvres rcvsim-bench prints.
#include <gtest/gtest.h>

#include "rcvsim/sim/experiments.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "rcvsim/world/world_builder.h"

namespace rcvsim {
namespace {

TEST(Rig, DrivesStraightTenMetresWithLittleDrift) {
  const StraightResult r = driveStraight(TrackedVehicleSettings{}, 10.0);
  EXPECT_GE(r.distance_m, 10.0);
  EXPECT_LT(r.drift_m, 0.3);
  // it reaches the normal gear's speed rather than crawling there by luck
  EXPECT_NEAR(r.top_speed, TrackedVehicleSettings{}.gear_max_speed[0], 0.1);
}

TEST(Rig, PivotsNinetyDegreesInPlace) {
  const PivotResult r = pivotInPlace(TrackedVehicleSettings{}, 90.0);
  EXPECT_TRUE(r.turned);
  EXPECT_LT(r.centre_shift_m, 0.3);
  // plausible for a 5 t tracked vehicle: neither stuck nor spinning like a toy
  EXPECT_GT(r.peak_rate_deg_s, 25.0);
  EXPECT_LT(r.peak_rate_deg_s, 90.0);
}

TEST(Rig, ClimbsATwentyCentimetreStep) {
  const CrossingResult r = climbStep(TrackedVehicleSettings{}, 0.20);
  EXPECT_TRUE(r.crossed) << "progress " << r.progress_m << " m";
}

TEST(Rig, HoldsStillOnFifteenDegreeSlopeWithHandbrake) {
  const SlopeHoldResult r = holdOnSlope(TrackedVehicleSettings{}, 15.0, true);
  EXPECT_LT(r.slide_m, 0.01);
}

TEST(Rig, CrossesBarPatternWithGuardAndJamsWithout) {
  TrackedVehicleSettings guarded;
  TrackedVehicleSettings unguarded;
  unguarded.guard_enabled = false;
  const double pitch = guarded.road_wheel_pitch;
  EXPECT_TRUE(crossBars(guarded, 0.10, 0.04, pitch, 8).crossed);
  EXPECT_FALSE(crossBars(unguarded, 0.10, 0.04, pitch, 8).crossed);
}

TEST(Rig, GuardWithFrictionGetsStuckOnBars) {
  TrackedVehicleSettings rubbing;
  rubbing.guard_frictionless = false;
  EXPECT_FALSE(crossBars(rubbing, 0.10, 0.04, rubbing.road_wheel_pitch, 8).crossed);
}

TEST(Rig, GuardContactsHaveZeroFriction) {
  // park the rig across bars so the guards carry it, then read the live contact manifolds
  for (bool frictionless : {true, false}) {
    TrackedVehicleSettings vehicle;
    vehicle.guard_frictionless = frictionless;
    PhysicsWorld physics;
    physics.createHeightfield(makeFlatTerrain(41, 41, 0.5), 0.8);
    for (int i = 0; i < 8; ++i) {
      ObstacleDef bar;
      bar.kind = ObstacleKind::Bar;
      bar.pose.position = Vec3(-1.6 + 0.46 * i + 0.23, 0, 0);
      bar.size = {0.04, 6.0, 0.10};
      addObstacle(physics, bar);
    }
    Pose spawn;
    spawn.position.z() = 0.12;
    TrackedVehicle rig(physics, vehicle, spawn);
    for (int i = 0; i < 240; ++i) {
      rig.applyControls(ControlFrame{}, 1.0 / 240);
      physics.step(1.0 / 240);
    }
    const GuardContactReport report = rig.guardContacts();
    ASSERT_GT(report.guard_contacts, 0) << "the guards should rest on the bars";
    if (frictionless)
      EXPECT_EQ(report.max_guard_friction, 0.0);
    else
      EXPECT_GT(report.max_guard_friction, 0.5);
  }
}

TEST(Rig, LowGearPushesHarderAndSlower) {
  TrackedVehicleSettings v;
  EXPECT_GT(v.gear_max_force[1], v.gear_max_force[0]);
  SimulationDef def;
  def.world.terrain.procedural.amplitude = 0;
  Simulation sim(def, makeFlatTerrain(81, 41, 0.5));
  ControlFrame low;
  low.throttle = 1;
  low.gear = Gear::Low;
  for (int i = 0; i < 3 * 240; ++i) sim.step(low);
  EXPECT_NEAR(sim.vehicle().forwardSpeed(), v.gear_max_speed[1], 0.05);
  bool saw_gear_event = false;
  for (const Event& e : sim.takeEvents()) saw_gear_event |= e.kind == EventKind::GearChanged;
  EXPECT_TRUE(saw_gear_event);
}

TEST(TrackCollision, SphereRigJumpsAQuarterOfTheRaycastVehicleAtMost) {
  const TrackedVehicleSettings vehicle;
  const WheelTrace sphere = traceSphereRigOverStep(vehicle, 1.5, 0.10);
  const WheelTrace raycast = traceRaycastOverStep(vehicle, 1.5, 0.10);
  ASSERT_TRUE(sphere.crossed);
  ASSERT_TRUE(raycast.crossed);
  // both wheels did climb the step, so the comparison is between real traces
  EXPECT_GT(sphere.z.back() - sphere.z.front(), 0.08);
  EXPECT_GT(raycast.z.back() - raycast.z.front(), 0.08);
  EXPECT_LE(sphere.max_step_dz_mm, 0.25 * raycast.max_step_dz_mm);
}

}  // namespace
}  // namespace rcvsim
