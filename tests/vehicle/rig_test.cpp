// Acceptance tests of the tracked-vehicle rig, through the same manoeuvres rcvsim-bench prints.
#include <gtest/gtest.h>

#include "experiments.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/sim/world_bodies.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

TEST(Rig, DrivesStraightTenMetresWithLittleDrift) {
  const StraightResult r = driveStraight(TrackedVehicleSettings{}, 10.0);
  EXPECT_GE(r.distance_m, 10.0);
  EXPECT_LT(r.drift_m, 0.3);
  // it reaches the normal gear's speed rather than crawling there by luck
  EXPECT_NEAR(r.top_speed, TrackedVehicleSettings{}.gearTopSpeed(Gear::Normal), 0.1);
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

// A track holds across a slope as long as its friction across does: Coulomb. The tracks' 0.64
// (Bullet's product of 0.8 and 0.8) times the lateral share 0.45 is 0.29, atan 16 degrees: the
// rig stands on 15 and slides on 20. Each wheel on its own hinge slid off 10 degrees already
// (the iterative solver at a 125:1 chassis-to-wheel mass ratio); the belts have no such joint.
TEST(Rig, StandsAcrossASlopeUpToItsLateralFrictionAndSlidesBeyond) {
  const TrackedVehicleSettings mv3;
  EXPECT_LT(standOnSideSlope(mv3, 15).slide_m, 0.01);
  EXPECT_GT(standOnSideSlope(mv3, 20).slide_m, 0.5);
  EXPECT_GT(standOnSideSlope(hingedVariant(mv3), 10).slide_m, 0.1);
}

// a hydrostatic drive holds at zero throttle: the belts stand still with the track's force
TEST(Rig, HoldsOnASteepSlopeWithoutTheHandbrake) {
  const SlopeHoldResult r = holdOnSlope(TrackedVehicleSettings{}, 25.0, false);
  EXPECT_LT(r.slide_m, 0.01);
  EXPECT_GT(holdOnSlope(hingedVariant(TrackedVehicleSettings{}), 10.0, false).slide_m, 0.1);
}

TEST(Rig, CrossesBarPatternWithGuardAndJamsWithout) {
  TrackedVehicleSettings guarded;
  TrackedVehicleSettings unguarded;
  unguarded.guard.reset();
  const double pitch = guarded.road_wheel_pitch;
  EXPECT_TRUE(crossBars(guarded, 0.14, 0.04, pitch, 8).crossed);
  EXPECT_FALSE(crossBars(unguarded, 0.14, 0.04, pitch, 8).crossed);
}

// the proving ground's crest case: a ramp that ends on a plateau. Balanced on the crest, the
// vehicle rests on its guards; they pull as the tracks' lower run does, so it goes over (before
// they did, it stood there from 20 degrees on)
TEST(Rig, GoesOverTheCrestOfAnInclineOntoItsPlateau) {
  const TrackedVehicleSettings mv3;
  for (double slope : {20.0, 30.0}) {
    const InclineResult r = climbIncline(mv3, slope, 0.8);
    EXPECT_TRUE(r.climbed) << slope << " deg: " << r.progress_m << " m in " << r.seconds << " s";
  }
  // beyond the data sheet: 45 degrees is past the traction limit (atan 0.8 = 38.7 degrees)
  EXPECT_FALSE(climbIncline(mv3, 45.0, 0.8).climbed);
}

// The climb limit is the traction limit: Bullet multiplies the two frictions, so tracks of 0.8
// on a ramp of 0.8 hold at most atan(0.64) = 32.6 degrees. Two degrees short of it the rig goes
// up and over the crest; two degrees past it, it slides back (each wheel takes its track's
// force by the load it carries, so the wheels on the crest are not starved).
TEST(Rig, ClimbsToTheTractionLimitAndNoFurther) {
  const TrackedVehicleSettings mv3;
  const double limit_deg = std::atan(mv3.track_friction * 0.8) * 180 / M_PI;
  const InclineResult below = climbIncline(mv3, limit_deg - 2, 0.8);
  EXPECT_TRUE(below.climbed) << limit_deg - 2 << " deg: " << below.progress_m << " m in "
                             << below.seconds << " s";
  const InclineResult above = climbIncline(mv3, limit_deg + 2, 0.8);
  EXPECT_FALSE(above.climbed) << limit_deg + 2 << " deg: " << above.progress_m << " m";
}

// ASTM E2830's sled: the rope's pull is the sled's friction, up to what the tracks can hold
// (0.64 of the vehicle's weight on the yard's ground); a sled that needs more stops it
TEST(Rig, PullsASledUpToItsTractionAndNoHeavier) {
  const TrackedVehicleSettings mv3;
  const double traction_n = mv3.track_friction * 0.8 * mv3.mass_kg * 9.81;
  const SledResult light = towSled(mv3, 4000);
  EXPECT_TRUE(light.pulled) << light.moved_m << " m";
  EXPECT_GT(light.pull_n, 0.3 * 4000 * 9.81) << "a crate on the ground is not a trolley";
  EXPECT_LT(light.pull_n, traction_n);
  const SledResult heavy = towSled(mv3, 6500);
  EXPECT_FALSE(heavy.pulled) << heavy.moved_m << " m at " << heavy.pull_n << " N";
}

// The hinged rig's guard is the paper's frictionless cuboid; the belt rig's is its track's lower
// run, a part of the belt with the track's friction.
TEST(Rig, TheHingedRigsGuardIsFrictionlessAndTheBeltRigsIsItsTracksLowerRun) {
  // park the rig across bars so the guards carry it, then read the live contact manifolds
  for (DriveMode mode : {DriveMode::HingeMotor, DriveMode::Belt}) {
    const double friction = mode == DriveMode::Belt ? 0.8 : 0.0;
    TrackedVehicleSettings vehicle;
    vehicle.drive_mode = mode;
    PhysicsWorld physics(rigPhysicsSettings(vehicle));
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
    auto rig = TrackedVehicle::create(physics, vehicle, spawn);
    ASSERT_TRUE(rig.ok()) << rig.describeErrors();
    for (int i = 0; i < 240; ++i) {
      rig.value()->applyControls(ControlFrame{}, 1.0 / 240);
      physics.step(1.0 / 240);
    }
    int guard_contacts = 0;
    double max_guard_friction = 0;
    const BodyId chassis = rig.value()->chassis();
    for (const ContactPoint& p : physics.contactPoints(chassis)) {
      if (rig.value()->partAt(chassis, p.child) != VehiclePart::Guard) continue;
      ++guard_contacts;
      max_guard_friction = std::max(max_guard_friction, p.friction);
    }
    ASSERT_GT(guard_contacts, 0) << "the guards should rest on the bars";
    if (friction == 0)
      EXPECT_EQ(max_guard_friction, 0.0);
    else
      EXPECT_GT(max_guard_friction, 0.5);
  }
}

TEST(Rig, SettingsBuiltInCodeAreCheckedWhenTheRigIsCreated) {
  TrackedVehicleSettings none;
  none.road_wheels_per_side = 0;  // was an infinite per-wheel force
  PhysicsWorld physics(rigPhysicsSettings(TrackedVehicleSettings{}));
  auto rig = TrackedVehicle::create(physics, none, Pose{});
  ASSERT_FALSE(rig.ok());
  EXPECT_EQ(rig.errors()[0].field, "tracks.road_wheels");
  TrackedVehicleSettings nan;
  nan.track_friction = std::nan("");
  auto bad = TrackedVehicle::create(physics, nan, Pose{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.errors()[0].field, "contact.track_friction");
  // the rig's solver needs are the world's settings, not an override behind its back
  PhysicsWorld plain;
  auto wrong_world = TrackedVehicle::create(plain, TrackedVehicleSettings{}, Pose{});
  ASSERT_FALSE(wrong_world.ok());
  EXPECT_EQ(wrong_world.errors()[0].field, "physics");
  EXPECT_EQ(physics.bodyCount(), 0) << "nothing is built from settings that fail";
}

TEST(Rig, LowGearPushesHarderAndSlower) {
  TrackedVehicleSettings v;
  EXPECT_GT(v.gearPeakForce(Gear::Low), v.gearPeakForce(Gear::Normal));
  SimulationDef def;
  def.world.terrain.procedural.amplitude = 0;
  const std::unique_ptr<Simulation> made = test::buildSimulation(def, makeFlatTerrain(81, 41, 0.5));
  Simulation& sim = *made;
  ControlFrame low;
  low.throttle = 1;
  low.gear = Gear::Low;
  bool saw_gear_event = false;
  for (int i = 0; i < 3 * 240; ++i) {
    sim.step(low);
    for (const Event& e : sim.events()) saw_gear_event |= e.kind() == EventKind::GearChanged;
  }
  EXPECT_NEAR(sim.vehicle().forwardSpeed(), v.gearTopSpeed(Gear::Low), 0.05);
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
