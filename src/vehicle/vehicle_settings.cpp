#include "rcvsim/vehicle/vehicle_settings.h"

#include <cmath>
#include <functional>
#include <sstream>

#include "rcvsim/core/files.h"
#include "rcvsim/core/link.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/core/toml_reader.h"

namespace rcvsim {

namespace {

using Settings = TrackedVehicleSettings;

// one number of the vehicle file: where it is written, its range, and where it goes; the file
// reader and validate() share this table, so a range is stated once
struct NumberField {
  const char* section;
  const char* key;
  double lo, hi;
  double& (*get)(Settings&);
};

#define RCVSIM_FIELD(section, key, lo, hi, member)                        \
  NumberField {                                                           \
    section, key, lo, hi, [](Settings& s) -> double& { return s.member; } \
  }

const NumberField kNumbers[] = {
    RCVSIM_FIELD("body", "mass_kg", 100, 100000, mass_kg),
    RCVSIM_FIELD("body", "hull_bottom", 0.0, 2.0, hull_bottom),
    RCVSIM_FIELD("body", "com_height", 0.05, 5.0, com_height),
    RCVSIM_FIELD("body", "com_forward", -2.0, 2.0, com_forward),
    RCVSIM_FIELD("tracks", "gauge", 0.2, 10, track_gauge),
    RCVSIM_FIELD("tracks", "width", 0.05, 2, track_width),
    RCVSIM_FIELD("tracks", "road_wheel_radius", 0.03, 1.5, road_wheel_radius),
    RCVSIM_FIELD("tracks", "road_wheel_pitch", 0.05, 3, road_wheel_pitch),
    RCVSIM_FIELD("tracks", "wheel_mass_kg", 0.5, 2000, wheel_mass_kg),
    RCVSIM_FIELD("tracks", "idler_radius", 0.03, 1.5, idler_radius),
    RCVSIM_FIELD("tracks", "idler_lift", 0.0, 1.5, idler_lift),
    RCVSIM_FIELD("tracks", "idler_offset", 0.05, 3, idler_offset),
    RCVSIM_FIELD("engine", "peak_torque_nm", 1, 1e5, engine.peak_torque_nm),
    RCVSIM_FIELD("engine", "peak_torque_rpm", 100, 2e4, engine.peak_torque_rpm),
    RCVSIM_FIELD("engine", "rated_power_kw", 0.1, 1e4, engine.rated_power_kw),
    RCVSIM_FIELD("engine", "rated_rpm", 100, 2e4, engine.rated_rpm),
    RCVSIM_FIELD("engine", "governed_rpm", 100, 2e4, engine.governed_rpm),
    RCVSIM_FIELD("transmission", "normal_ratio", 1, 1e4, transmission.ratios[0]),
    RCVSIM_FIELD("transmission", "low_ratio", 1, 1e4, transmission.ratios[1]),
    RCVSIM_FIELD("transmission", "sprocket_radius", 0.02, 2, transmission.sprocket_radius),
    RCVSIM_FIELD("transmission", "efficiency", 0.1, 1, transmission.efficiency),
    RCVSIM_FIELD("drive", "steering_gain", 0.05, 1.0, steering_gain),
    RCVSIM_FIELD("drive", "brake_force", 100, 5e6, brake_force),
    RCVSIM_FIELD("drive", "rolling_resistance", 0.0, 0.5, rolling_resistance),
    RCVSIM_FIELD("contact", "track_friction", 0.05, 3.0, track_friction),
    RCVSIM_FIELD("contact", "lateral_friction_scale", 0.05, 1.0, lateral_friction_scale),
    RCVSIM_FIELD("contact", "track_stiffness", 0.0, 1e9, track_stiffness),
    RCVSIM_FIELD("contact", "track_damping", 0.0, 1e8, track_damping),
};

#undef RCVSIM_FIELD

struct IntegerField {
  const char* section;
  const char* key;
  int lo, hi;
  int& (*get)(Settings&);
};

const IntegerField kIntegers[] = {
    {"tracks", "road_wheels", 2, 16, [](Settings& s) -> int& { return s.road_wheels_per_side; }},
    {"contact", "solver_iterations", 1, 200,
     [](Settings& s) -> int& { return s.solver_iterations; }},
};

constexpr double kHullSizeRange[2] = {0.1, 20};
constexpr double kGuardClearance[2] = {0.0, 0.3}, kGuardHeight[2] = {0.02, 1.0};
constexpr double kCameraReach = 20;  // a camera mount lies within this of the origin (m)

std::string field(const char* section, const char* key) {
  return std::string(section) + "." + key;
}

std::string formatRange(double lo, double hi) {
  std::ostringstream out;
  out << "[" << lo << ", " << hi << "]";
  return out.str();
}

// a vehicle the tracks could not carry its own forces with: past about four times its weight
// the solver flings a light body about (the stability guard then resets it every step)
constexpr double kMaxForceOverWeight = 4.0;
// wheels much lighter than the chassis they carry make the hinges' solver diverge
constexpr double kMaxChassisOverWheel = 400.0;
constexpr double kGravity = 9.81;

void checkCamera(const CameraMount& c, size_t i, std::vector<Error>& errors) {
  const std::string at = "cameras[" + std::to_string(i) + "]";
  auto fail = [&](const char* key, const std::string& message) {
    errors.push_back(Error{"", 0, 0, at + "." + key, message});
  };
  if (c.name.empty()) fail("name", "every camera needs a name");
  if (!c.position.allFinite() || c.position.cwiseAbs().maxCoeff() > kCameraReach)
    fail("position", "each coordinate must lie in " + formatRange(-kCameraReach, kCameraReach));
  if (!(std::abs(c.yaw_deg) <= 180)) fail("yaw_deg", "must lie in [-180, 180]");
  if (!(std::abs(c.pitch_deg) <= 90)) fail("pitch_deg", "must lie in [-90, 90]");
  if (!(c.fov_deg >= 5 && c.fov_deg <= 170)) fail("fov_deg", "must lie in [5, 170]");
}

}  // namespace

std::vector<WheelPlace> TrackedVehicleSettings::wheelPlaces() const {
  std::vector<WheelPlace> wheels;
  const double first_x = 0.5 * contactLength(), idler_z = idler_lift + idler_radius;
  for (const bool left : {true, false}) {
    const double y = (left ? 0.5 : -0.5) * track_gauge;
    wheels.push_back({Vec3(first_x + idler_offset, y, idler_z), idler_radius, left, true});
    for (int i = 0; i < road_wheels_per_side; ++i)
      wheels.push_back(
          {Vec3(first_x - i * road_wheel_pitch, y, road_wheel_radius), road_wheel_radius, left});
    wheels.push_back({Vec3(-first_x - idler_offset, y, idler_z), idler_radius, left, true});
  }
  return wheels;
}

double EngineSettings::torqueAt(double rpm) const {
  if (rpm <= peak_torque_rpm) return peak_torque_nm;
  if (rpm <= rated_rpm)
    return peak_torque_nm + (ratedTorque() - peak_torque_nm) * (rpm - peak_torque_rpm) /
                                (rated_rpm - peak_torque_rpm);
  if (rpm < governed_rpm) return ratedTorque() * (governed_rpm - rpm) / (governed_rpm - rated_rpm);
  return 0.0;
}

double TrackedVehicleSettings::gearTopSpeed(Gear gear) const {
  const double sprocket_rad_s = engine.governed_rpm * M_PI / 30 / transmission.ratios[size_t(gear)];
  return sprocket_rad_s * transmission.sprocket_radius;
}

double TrackedVehicleSettings::gearPeakForce(Gear gear) const {
  return engine.peak_torque_nm * transmission.ratios[size_t(gear)] * transmission.efficiency /
         transmission.sprocket_radius;
}

std::array<TrackDrive, 2> TrackedVehicleSettings::trackDrives(
    const ControlFrame& control, const std::array<double, 2>& ground_speeds) const {
  if (control.handbrake) return {TrackDrive{0.0, 0.5 * brake_force}, {0.0, 0.5 * brake_force}};
  const double ratio = transmission.ratios[size_t(control.gear)];
  const double throttle = std::clamp<double>(control.throttle, -1, 1);
  const double steering = steering_gain * std::clamp<double>(control.steering, -1, 1);
  const double top = gearTopSpeed(control.gear);
  // one engine turns both sprockets through the gear: it turns with the faster track, and each
  // track takes half its torque
  const double track_speed = std::max(std::abs(ground_speeds[0]), std::abs(ground_speeds[1]));
  const double rpm = track_speed / transmission.sprocket_radius * ratio * 30 / M_PI;
  const double pull =
      0.5 * engine.torqueAt(rpm) * ratio * transmission.efficiency / transmission.sprocket_radius;
  std::array<TrackDrive, 2> drives;
  for (size_t side : {0u, 1u}) {
    const double speed = top * std::clamp(throttle + (side == 0 ? steering : -steering), -1.0, 1.0);
    // A track running ahead of its speed (downhill, the throttle eased, a pivot's inner track) is
    // held back by the engine through the gear, as firmly as it pulls at its peak: with the
    // curve's torque there, none past high idle, a 10 degree slope ran the vehicle away to
    // 3.9 m/s in the low gear.
    const bool ahead = speed >= 0 ? ground_speeds[side] > speed : ground_speeds[side] < speed;
    drives[side] = {speed, ahead ? 0.5 * gearPeakForce(control.gear) : pull};
  }
  return drives;
}

std::vector<Vec3> TrackedVehicleSettings::hullPoints() const {
  std::vector<Vec3> points;
  const double end = hull_size.x() / 2, knee = hullKnee(), rise = hullEndRise();
  for (double x : {-1.0, 1.0})
    for (double y : {-0.5 * hull_size.y(), 0.5 * hull_size.y()}) {
      points.push_back(Vec3(x * end, y, hull_bottom + hull_size.z()));
      points.push_back(Vec3(x * end, y, hull_bottom + rise));
      points.push_back(Vec3(x * knee, y, hull_bottom));
    }
  return points;
}

std::vector<Error> TrackedVehicleSettings::rangeErrors() const {
  std::vector<Error> errors;
  Settings copy = *this;  // the table's accessors hand out references to a mutable object
  auto outside = [&](const std::string& path, double value, double lo, double hi) {
    // written so that NaN is outside too
    if (!(value >= lo && value <= hi))
      errors.push_back(
          Error{"", 0, 0, path, "value is not finite or out of range " + formatRange(lo, hi)});
  };
  for (const NumberField& f : kNumbers) outside(field(f.section, f.key), f.get(copy), f.lo, f.hi);
  for (const IntegerField& f : kIntegers) outside(field(f.section, f.key), f.get(copy), f.lo, f.hi);
  for (int i = 0; i < 3; ++i)
    outside("body.hull_size", hull_size[i], kHullSizeRange[0], kHullSizeRange[1]);
  if (guard) {
    outside("guard.clearance", guard->clearance, kGuardClearance[0], kGuardClearance[1]);
    outside("guard.height", guard->height, kGuardHeight[0], kGuardHeight[1]);
    outside("guard.friction", guard->friction, 0.0, 3.0);
  }
  for (size_t i = 0; i < cameras.size(); ++i) checkCamera(cameras[i], i, errors);
  return errors;
}

std::vector<Error> TrackedVehicleSettings::consistencyErrors() const {
  std::vector<Error> errors;
  auto check = [&errors](bool ok, const char* path, const std::string& message) {
    if (!ok) errors.push_back(Error{"", 0, 0, path, message});
  };
  const int wheels = 2 * (road_wheels_per_side + 2);
  const double chassis_mass = mass_kg - wheels * wheel_mass_kg;
  check(chassis_mass > 0, "body.mass_kg",
        "must be more than the wheels' total mass (" + std::to_string(wheels * wheel_mass_kg) +
            " kg)");
  check(chassis_mass <= kMaxChassisOverWheel * wheel_mass_kg, "tracks.wheel_mass_kg",
        "wheels under 1/400 of the chassis' mass make the rig's joints diverge");
  check(track_gauge > track_width, "tracks.gauge", "must be wider than one track");
  check(road_wheel_pitch >= 2 * road_wheel_radius * 0.9, "tracks.road_wheel_pitch",
        "road wheels would overlap each other");
  check(!guard || hull_bottom > guard->clearance, "body.hull_bottom",
        "hull would hang below the guards");
  check(com_height > 0 && com_height < hull_bottom + hull_size.z(), "body.com_height",
        "centre of mass must lie within the hull's height");
  check(std::abs(com_forward) < 0.5 * contactLength(), "body.com_forward",
        "centre of mass must lie between the first and last road wheel");
  check(engine.rated_rpm > engine.peak_torque_rpm, "engine.rated_rpm",
        "the rated speed must lie above the peak torque's");
  check(engine.governed_rpm > engine.rated_rpm, "engine.governed_rpm",
        "the governed speed must lie above the rated speed");
  check(engine.ratedTorque() <= engine.peak_torque_nm, "engine.rated_power_kw",
        "the rated power's torque (" + std::to_string(int(engine.ratedTorque())) +
            " N m) is more than the peak torque");
  check(transmission.ratios[1] >= transmission.ratios[0], "transmission.low_ratio",
        "the low gear must reduce at least as much as the normal gear");
  const double weight = mass_kg * kGravity;
  for (const auto& [path, force] :
       {std::pair{"transmission.normal_ratio", gearPeakForce(Gear::Normal)},
        std::pair{"transmission.low_ratio", gearPeakForce(Gear::Low)},
        std::pair{"drive.brake_force", brake_force}})
    check(force <= kMaxForceOverWeight * weight, path,
          "a pull of " + std::to_string(int(force)) +
              " N, more than 4 times the vehicle's weight (" + std::to_string(int(weight)) +
              " N): no track carries that; lower the force or raise body.mass_kg");
  return errors;
}

std::vector<Error> TrackedVehicleSettings::validate() const {
  std::vector<Error> errors = rangeErrors();
  // consistency checks on out-of-range values would only repeat the same problem
  if (errors.empty()) errors = consistencyErrors();
  return errors;
}

namespace {

// [drive]'s speeds and forces before the engine gave them
constexpr const char* kFormerDriveKeys[] = {"normal_max_speed", "low_max_speed", "normal_max_force",
                                            "low_max_force"};

void readNumbers(TomlTable& root, Settings& s) {
  for (const char* section : {"body", "tracks", "drive", "engine", "transmission", "contact"}) {
    root.table(section, [&](TomlTable& t) {
      for (const NumberField& f : kNumbers)
        if (std::string(f.section) == section) t.number(f.key, f.get(s), f.lo, f.hi);
      for (const IntegerField& f : kIntegers)
        if (std::string(f.section) == section) t.integer(f.key, f.get(s), f.lo, f.hi);
      if (std::string(section) == "body")
        t.vec3("hull_size", s.hull_size, kHullSizeRange[0], kHullSizeRange[1]);
      if (std::string(section) == "drive") {
        for (const char* key : kFormerDriveKeys)
          if (t.has(key))
            t.fail(key,
                   "a gear's speed and force come from [engine] and [transmission] now (the "
                   "engine's torque curve, the gear's ratio and the sprocket); remove it");
        t.choice("mode", s.drive_mode,
                 {{"hinge_motor", DriveMode::HingeMotor}, {"belt", DriveMode::Belt}});
      }
    });
  }
  root.table("guard", [&](TomlTable& t) {
    t.number("clearance", s.guard->clearance, kGuardClearance[0], kGuardClearance[1]);
    t.number("height", s.guard->height, kGuardHeight[0], kGuardHeight[1]);
  });
}

void readCapabilities(TomlTable& root, Settings& s) {
  root.table("capabilities", [&](TomlTable& t) {
    t.number("tolerance", s.capabilities.tolerance, 0.01, 1.0);
    for (const std::string& key : capabilityKeys()) {
      if (!t.has(key.c_str())) continue;
      double value = 0;
      t.number(key.c_str(), value, 0.0, 1e4);
      s.capabilities.claimed.push_back({key, value});
    }
  });
}

void readCameras(TomlTable& root, Settings& s) {
  bool cameras_given = false;
  std::vector<CameraMount> cameras;
  root.tables("cameras", [&](TomlTable& t, size_t) {
    cameras_given = true;
    CameraMount mount;
    t.string("name", mount.name);
    if (mount.name.empty()) t.fail(nullptr, "every camera needs a name");
    t.vec3("position", mount.position, -kCameraReach, kCameraReach);
    t.number("yaw_deg", mount.yaw_deg, -180, 180);
    t.number("pitch_deg", mount.pitch_deg, -90, 90);
    t.number("fov_deg", mount.fov_deg, 5, 170);
    for (size_t j = 0; j < cameras.size(); ++j)
      if (!mount.name.empty() && cameras[j].name == mount.name)
        t.fail("name", "cameras[" + std::to_string(j) + "] is also named " + quote(mount.name) +
                           "; camera names must be unique");
    cameras.push_back(mount);
  });
  if (cameras.size() > size_t(kMaxLinkCameras))
    root.fail("cameras", std::to_string(cameras.size()) + " cameras, more than the " +
                             std::to_string(kMaxLinkCameras) +
                             " a vehicle may have (the radio link marks a failed camera by a bit "
                             "of 32)");
  if (cameras_given) s.cameras = cameras;
}

}  // namespace

const std::vector<std::string>& capabilityKeys() {
  static const std::vector<std::string> keys = {"top_speed_low_mps",
                                                "top_speed_normal_mps",
                                                "time_to_90_normal_s",
                                                "braking_normal_m",
                                                "pivot_rate_deg_s",
                                                "turn_radius_25_m",
                                                "turn_radius_50_m",
                                                "turn_radius_100_m",
                                                "incline_climbed_deg",
                                                "incline_held_handbrake_deg",
                                                "incline_held_free_deg",
                                                "step_m",
                                                "bars_m",
                                                "gap_m",
                                                "side_slope_deg"};
  return keys;
}

Result<TrackedVehicleSettings> parseVehicleSettings(const std::string& text,
                                                    const std::string& source_name) {
  Result<toml::table> parsed = parseToml(text, source_name);
  if (!parsed) return parsed.errors();
  TrackedVehicleSettings s;
  std::vector<Error> errors;
  TomlTable root(&parsed.value(), "", source_name, errors);
  root.string("name", s.name);
  readNumbers(root, s);
  readCameras(root, s);
  readCapabilities(root, s);
  root.finish();
  // the reader checked each value's range where it stands; what is left is how they fit
  if (errors.empty()) {
    for (Error e : s.consistencyErrors()) {
      e.file = source_name;
      // point at the value where the file sets it (a default has no place in the file)
      const auto node = parsed.value().at_path(e.field);
      if (node) {
        e.line = int(node.node()->source().begin.line);
        e.column = int(node.node()->source().begin.column);
      }
      errors.push_back(std::move(e));
    }
  }
  if (!errors.empty()) return errors;
  return s;
}

Result<TrackedVehicleSettings> loadVehicleSettings(const std::string& path) {
  Result<std::string> text = readFileLimited(path, kMaxVehicleFileBytes, "vehicle file");
  if (!text) return text.errors();
  return parseVehicleSettings(text.value(), path);
}

}  // namespace rcvsim
