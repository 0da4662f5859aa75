#include <gtest/gtest.h>

#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim {
namespace {

TEST(VehicleFile, ShippedFileLoadsAndMatchesTheDefaults) {
  Result<TrackedVehicleSettings> loaded =
      loadVehicleSettings(RCVSIM_SOURCE_DIR "/assets/vehicles/mv3.toml");
  ASSERT_TRUE(loaded.ok()) << loaded.describeErrors();
  const TrackedVehicleSettings defaults;
  // the file documents the defaults; if one drifts from the other, this says which
  EXPECT_EQ(loaded->mass_kg, defaults.mass_kg);
  EXPECT_EQ(loaded->com_forward, defaults.com_forward);
  EXPECT_EQ(loaded->road_wheels_per_side, defaults.road_wheels_per_side);
  EXPECT_EQ(loaded->idler_lift, defaults.idler_lift);
  EXPECT_EQ(loaded->engine.peak_torque_nm, defaults.engine.peak_torque_nm);
  EXPECT_EQ(loaded->engine.rated_power_kw, defaults.engine.rated_power_kw);
  EXPECT_EQ(loaded->engine.governed_rpm, defaults.engine.governed_rpm);
  EXPECT_EQ(loaded->transmission.ratios, defaults.transmission.ratios);
  EXPECT_EQ(loaded->transmission.sprocket_radius, defaults.transmission.sprocket_radius);
  EXPECT_EQ(loaded->transmission.efficiency, defaults.transmission.efficiency);
  EXPECT_EQ(loaded->steering_gain, defaults.steering_gain);
  EXPECT_EQ(loaded->lateral_friction_scale, defaults.lateral_friction_scale);
  EXPECT_EQ(loaded->track_stiffness, defaults.track_stiffness);
  EXPECT_EQ(loaded->track_damping, defaults.track_damping);
  EXPECT_EQ(loaded->solver_iterations, defaults.solver_iterations);
  ASSERT_EQ(loaded->cameras.size(), defaults.cameras.size());
  for (size_t i = 0; i < defaults.cameras.size(); ++i) {
    EXPECT_EQ(loaded->cameras[i].name, defaults.cameras[i].name);
    EXPECT_EQ(loaded->cameras[i].yaw_deg, defaults.cameras[i].yaw_deg);
    EXPECT_EQ(loaded->cameras[i].position, defaults.cameras[i].position);
  }
}

std::string cameras(int count, const std::string& name = "cam") {
  std::string text;
  for (int i = 0; i < count; ++i)
    text += "[[cameras]]\nname = \"" + name + (name == "cam" ? std::to_string(i) : "") +
            "\"\nposition = [1.0, 0.0, 1.0]\n";
  return text;
}

TEST(VehicleFile, CameraNamesAreUniqueAndAtMostThirtyTwo) {
  Result<TrackedVehicleSettings> twice = parseVehicleSettings(cameras(2, "front"), "twice.toml");
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.errors()[0].field, "cameras[1].name");
  EXPECT_EQ(twice.errors()[0].line, 5);
  EXPECT_NE(twice.errors()[0].message.find("cameras[0] is also named \"front\""), std::string::npos)
      << twice.describeErrors();
  // the link's failed cameras are a 32-bit mask: a 33rd camera could never fail
  Result<TrackedVehicleSettings> many = parseVehicleSettings(cameras(40), "many.toml");
  ASSERT_FALSE(many.ok());
  EXPECT_EQ(many.errors()[0].field, "cameras");
  EXPECT_NE(many.errors()[0].message.find("40 cameras, more than the 32 a vehicle may have"),
            std::string::npos)
      << many.describeErrors();
  EXPECT_TRUE(parseVehicleSettings(cameras(32), "most.toml").ok());
}

TEST(VehicleFile, BadValuesNameFileLineAndField) {
  const std::string text =
      "name = \"test\"\n"
      "[body]\n"
      "mass_kg = -5\n"
      "[tracks]\n"
      "road_wheel = 6\n"
      "gauge = \"wide\"\n"
      "[drive]\n"
      "mode = \"hinge_motr\"\n";
  Result<TrackedVehicleSettings> parsed = parseVehicleSettings(text, "bad.toml");
  ASSERT_FALSE(parsed.ok());
  const auto& errors = parsed.errors();
  ASSERT_EQ(errors.size(), 4u) << parsed.describeErrors();
  EXPECT_EQ(errors[0].describe().substr(0, 24), "bad.toml:3:11: body.mass");
  EXPECT_EQ(errors[0].field, "body.mass_kg");
  EXPECT_NE(errors[0].message.find("out of range"), std::string::npos);
  EXPECT_EQ(errors[1].field, "tracks.gauge");
  EXPECT_EQ(errors[1].line, 6);
  EXPECT_EQ(errors[2].field, "tracks.road_wheel");
  EXPECT_NE(errors[2].message.find("did you mean `road_wheels`"), std::string::npos);
  EXPECT_EQ(errors[3].field, "drive.mode");
  EXPECT_NE(errors[3].message.find("hinge_motor"), std::string::npos);
}

TEST(VehicleFile, SyntaxErrorAndInconsistentValuesAreReported) {
  Result<TrackedVehicleSettings> syntax =
      parseVehicleSettings("[body\nmass_kg = 1\n", "syntax.toml");
  ASSERT_FALSE(syntax.ok());
  EXPECT_EQ(syntax.errors()[0].line, 1);
  Result<TrackedVehicleSettings> overlap =
      parseVehicleSettings("[tracks]\nroad_wheel_radius = 0.4\nroad_wheel_pitch = 0.3\n", "o.toml");
  ASSERT_FALSE(overlap.ok());
  EXPECT_EQ(overlap.errors()[0].field, "tracks.road_wheel_pitch");
  EXPECT_EQ(overlap.errors()[0].file, "o.toml");
  Result<TrackedVehicleSettings> missing = loadVehicleSettings("/nonexistent/vehicle.toml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.errors()[0].file, "/nonexistent/vehicle.toml");
}

TEST(VehicleFile, ForcesTheMassCannotCarryAreRefused) {
  // in range one by one, together an endless reset loop: 700 kg pushed by 1.6 MN
  const std::string text =
      "[body]\nmass_kg = 700\n[tracks]\nwheel_mass_kg = 5\n[transmission]\n"
      "normal_ratio = 1000\nlow_ratio = 1000\n";
  Result<TrackedVehicleSettings> parsed = parseVehicleSettings(text, "light.toml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.errors()[0].field, "transmission.normal_ratio");
  EXPECT_EQ(parsed.errors()[0].line, 6);  // where the file sets it
  EXPECT_NE(parsed.errors()[0].message.find("4 times the vehicle's weight"), std::string::npos);
  // wheels far too light for their chassis make the joints diverge
  Result<TrackedVehicleSettings> wheels =
      parseVehicleSettings("[body]\nmass_kg = 100000\n[tracks]\nwheel_mass_kg = 1\n", "w.toml");
  ASSERT_FALSE(wheels.ok());
  EXPECT_EQ(wheels.errors()[0].field, "tracks.wheel_mass_kg");
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

TEST(VehicleFile, CapabilitiesAreClaimedFiguresWithATolerance) {
  Result<TrackedVehicleSettings> v = parseVehicleSettings(
      "[capabilities]\ntolerance = 0.2\nstep_m = 0.3\nincline_climbed_deg = 37\n", "v.toml");
  ASSERT_TRUE(v.ok()) << v.describeErrors();
  EXPECT_DOUBLE_EQ(v->capabilities.tolerance, 0.2);
  ASSERT_EQ(v->capabilities.claimed.size(), 2u);
  // in the data sheet's order, whatever the file's
  EXPECT_EQ(v->capabilities.claimed[0].key, "incline_climbed_deg");
  EXPECT_EQ(v->capabilities.claimed[1].key, "step_m");
  Result<TrackedVehicleSettings> typo =
      parseVehicleSettings("[capabilities]\nstepp_m = 0.3\n", "v.toml");
  ASSERT_FALSE(typo.ok());
  EXPECT_EQ(typo.errors().front().line, 2) << typo.describeErrors();
  EXPECT_NE(typo.describeErrors().find("stepp_m"), std::string::npos);
}

TEST(VehicleFile, TheFormerDriveSpeedsAndForcesSayWhereTheyWent) {
  Result<TrackedVehicleSettings> parsed =
      parseVehicleSettings("[drive]\nsteering_gain = 0.6\nnormal_max_speed = 1.6\n", "old.toml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.errors()[0].field, "drive.normal_max_speed");
  EXPECT_EQ(parsed.errors()[0].line, 3);
  EXPECT_NE(parsed.errors()[0].message.find("[engine] and [transmission]"), std::string::npos)
      << parsed.describeErrors();
}

TEST(VehicleFile, AnEngineCurveOutOfOrderIsRefusedAtItsKey) {
  Result<TrackedVehicleSettings> parsed =
      parseVehicleSettings("[engine]\nrated_rpm = 2500\ngoverned_rpm = 2400\n", "curve.toml");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.errors()[0].field, "engine.governed_rpm");
  EXPECT_EQ(parsed.errors()[0].line, 3);
}

TEST(Engine, TheTorqueCurvePassesThroughItsFigures) {
  const EngineSettings e;
  EXPECT_DOUBLE_EQ(e.torqueAt(900), e.peak_torque_nm);
  EXPECT_DOUBLE_EQ(e.torqueAt(e.peak_torque_rpm), e.peak_torque_nm);
  EXPECT_NEAR(e.torqueAt(e.rated_rpm) * e.rated_rpm * M_PI / 30, e.rated_power_kw * 1000, 1e-6);
  EXPECT_DOUBLE_EQ(e.torqueAt(e.governed_rpm), 0.0);
  EXPECT_DOUBLE_EQ(e.torqueAt(3000), 0.0);
  // falling all the way from the peak torque's speed: the speed falls as the load grows
  for (double rpm = e.peak_torque_rpm; rpm < e.governed_rpm; rpm += 50)
    EXPECT_GT(e.torqueAt(rpm), e.torqueAt(rpm + 50)) << rpm;
}

TEST(Engine, EachTrackPullsWithHalfTheEngineTorqueThroughItsGear) {
  const TrackedVehicleSettings v;
  // standing: the peak torque; a pivot counter-rotates the tracks with the same pull each
  const std::array<TrackDrive, 2> pivot = v.trackDrives(ControlFrame{0, 1}, {0, 0});
  EXPECT_NEAR(pivot[0].max_force, 0.5 * v.gearPeakForce(Gear::Normal), 1e-6);
  EXPECT_NEAR(pivot[0].speed, -pivot[1].speed, 1e-12);
  EXPECT_GT(pivot[0].speed, 0);
  // the low gear pulls harder and more slowly
  ControlFrame low{1, 0, Gear::Low};
  EXPECT_GT(v.trackDrives(low, {0, 0})[0].max_force, 2 * pivot[0].max_force);
  EXPECT_NEAR(v.trackDrives(low, {0, 0})[0].speed, v.gearTopSpeed(Gear::Low), 1e-12);
  // at the top speed of the gear the engine is at high idle: no pull is left
  const double top = v.gearTopSpeed(Gear::Normal);
  EXPECT_NEAR(top, 1.6, 0.01);
  EXPECT_NEAR(v.trackDrives(ControlFrame{1, 0}, {top, top})[0].max_force, 0.0, 1e-6);
  // a track running ahead of its speed (downhill) is held back by the engine through the gear
  const std::array<TrackDrive, 2> downhill = v.trackDrives(low, {1.5, 1.5});
  EXPECT_NEAR(downhill[0].max_force, 0.5 * v.gearPeakForce(Gear::Low), 1e-6);
  EXPECT_NEAR(v.trackDrives(ControlFrame{0, 0}, {0.5, -0.5})[1].max_force,
              0.5 * v.gearPeakForce(Gear::Normal), 1e-6);
  // the handbrake holds both tracks with the brake's force
  ControlFrame brake{1, 0, Gear::Normal, true};
  EXPECT_EQ(v.trackDrives(brake, {1, 1})[1].speed, 0.0);
  EXPECT_EQ(v.trackDrives(brake, {1, 1})[1].max_force, 0.5 * v.brake_force);
}

}  // namespace
}  // namespace rcvsim
