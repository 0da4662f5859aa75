#include "rcvsim/vehicle/vehicle_settings.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "toml_reader.h"

namespace rcvsim {

std::vector<Error> TrackedVehicleSettings::validate() const {
  std::vector<Error> errors;
  auto check = [&errors](bool ok, const char* field, const std::string& message) {
    if (!ok) errors.push_back(Error{"", 0, 0, field, message});
  };
  const int wheels = 2 * (road_wheels_per_side + 2);
  check(mass_kg > wheels * wheel_mass_kg, "body.mass_kg",
        "must be more than the wheels' total mass (" + std::to_string(wheels * wheel_mass_kg) +
            " kg)");
  check(track_gauge > track_width, "tracks.gauge", "must be wider than one track");
  check(road_wheel_pitch >= 2 * road_wheel_radius * 0.9, "tracks.road_wheel_pitch",
        "road wheels would overlap each other");
  check(hull_bottom > guard_clearance, "body.hull_bottom", "hull would hang below the guards");
  check(com_height > 0 && com_height < hull_bottom + hull_size.z(), "body.com_height",
        "centre of mass must lie within the hull's height");
  check(std::abs(com_forward) < 0.5 * contactLength(), "body.com_forward",
        "centre of mass must lie between the first and last road wheel");
  check(gear_max_force[1] >= gear_max_force[0], "drive.low_max_force",
        "the low gear must give at least the normal gear's force");
  check(gear_max_speed[1] <= gear_max_speed[0], "drive.low_max_speed",
        "the low gear must not be faster than the normal gear");
  return errors;
}

Result<TrackedVehicleSettings> parseVehicleSettings(const std::string& text,
                                                    const std::string& source_name) {
  Result<toml::table> parsed = parseToml(text, source_name);
  if (!parsed) return parsed.errors();
  TrackedVehicleSettings s;
  std::vector<Error> errors;
  TomlTable root(&parsed.value(), "", source_name, errors);
  root.string("name", s.name);
  root.table("body", [&](TomlTable& t) {
    t.number("mass_kg", s.mass_kg, 100, 100000);
    t.vec3("hull_size", s.hull_size, 0.1, 20);
    t.number("hull_bottom", s.hull_bottom, 0.0, 2.0);
    t.number("com_height", s.com_height, 0.05, 5.0);
    t.number("com_forward", s.com_forward, -2.0, 2.0);
  });
  root.table("tracks", [&](TomlTable& t) {
    t.number("gauge", s.track_gauge, 0.2, 10);
    t.number("width", s.track_width, 0.05, 2);
    t.integer("road_wheels", s.road_wheels_per_side, 2, 16);
    t.number("road_wheel_radius", s.road_wheel_radius, 0.03, 1.5);
    t.number("road_wheel_pitch", s.road_wheel_pitch, 0.05, 3);
    t.number("wheel_mass_kg", s.wheel_mass_kg, 0.5, 2000);
    t.number("idler_radius", s.idler_radius, 0.03, 1.5);
    t.number("idler_lift", s.idler_lift, 0.0, 1.5);
    t.number("idler_offset", s.idler_offset, 0.05, 3);
  });
  root.table("guard", [&](TomlTable& t) {
    t.boolean("enabled", s.guard_enabled);
    t.boolean("frictionless", s.guard_frictionless);
    t.number("clearance", s.guard_clearance, 0.0, 0.3);
    t.number("height", s.guard_height, 0.02, 1.0);
  });
  root.table("drive", [&](TomlTable& t) {
    t.choice(
        "mode", s.drive_mode,
        {{"hinge_motor", DriveMode::HingeMotor}, {"applied_torque", DriveMode::AppliedTorque}});
    t.number("normal_max_speed", s.gear_max_speed[0], 0.1, 30);
    t.number("low_max_speed", s.gear_max_speed[1], 0.05, 30);
    t.number("normal_max_force", s.gear_max_force[0], 100, 2e6);
    t.number("low_max_force", s.gear_max_force[1], 100, 2e6);
    t.number("steering_gain", s.steering_gain, 0.05, 1.0);
    t.number("brake_force", s.brake_force, 100, 5e6);
    t.number("rolling_resistance", s.rolling_resistance, 0.0, 0.5);
  });
  root.table("contact", [&](TomlTable& t) {
    t.number("track_friction", s.track_friction, 0.05, 3.0);
    t.number("lateral_friction_scale", s.lateral_friction_scale, 0.05, 1.0);
    t.integer("solver_iterations", s.solver_iterations, 1, 200);
  });
  bool cameras_given = false;
  std::vector<CameraMount> cameras;
  root.tables("cameras", [&](TomlTable& t, size_t) {
    cameras_given = true;
    CameraMount mount;
    t.string("name", mount.name);
    if (mount.name.empty()) t.fail(nullptr, "every camera needs a name");
    t.vec3("position", mount.position, -20, 20);
    t.number("yaw_deg", mount.yaw_deg, -180, 180);
    t.number("pitch_deg", mount.pitch_deg, -90, 90);
    t.number("fov_deg", mount.fov_deg, 5, 170);
    cameras.push_back(mount);
  });
  if (cameras_given) s.cameras = cameras;
  root.finish();
  // consistency checks name the field; they have no line of their own beyond the file
  for (Error e : s.validate()) {
    e.file = source_name;
    errors.push_back(std::move(e));
  }
  if (!errors.empty()) return errors;
  return s;
}

Result<TrackedVehicleSettings> loadVehicleSettings(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, 0, "", "cannot open vehicle file"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseVehicleSettings(text.str(), path);
}

}  // namespace rcvsim
