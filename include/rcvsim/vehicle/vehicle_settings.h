// Every parameter of the tracked-vehicle rig, with MV-3-like defaults (Jolt-style Settings).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

/// How the drive applies force to the wheels.
enum class DriveMode {
  Belt,        ///< wheels fixed in the chassis, a belt per track over them (default, see rig)
  HingeMotor,  ///< each wheel its own body on a hinge with a velocity motor (the paper's rig)
};

/// A camera fixed to the vehicle (vehicle frame: x forward, y left, z up).
struct CameraMount {
  std::string name;              ///< e.g. "front", "rear_left"
  Vec3 position = Vec3::Zero();  ///< mount point in the chassis frame (m)
  double yaw_deg = 0.0;          ///< heading relative to forward, positive to the right (deg)
  double pitch_deg = 0.0;        ///< positive looks up (deg)
  double fov_deg = 70.0;         ///< vertical field of view (deg)
};

/// Tools fitted to the vehicle.
struct FittedTools {
  bool spike = false;   ///< the pointed ram at the front
  bool shield = false;  ///< the armour plate on the rear deck
};

/// The hard guides along a track, modelled as one convex slide per track between the wheels.
struct TrackGuard {
  double clearance = 0.03;  ///< underside above the contact line (m)
  double height = 0.18;     ///< height of the slide (m)
  /// Friction against what it slides on: the real guides are hard and smooth, and any grip here
  /// would hold the vehicle on bars it must slide over (rcvsim-bench rig shows it).
  double friction = 0.0;
};

/// Where a wheel of the rig sits: a road wheel or a raised idler.
struct WheelPlace {
  Vec3 centre = Vec3::Zero();  ///< in the chassis frame (m)
  double radius = 0.0;         ///< m
  bool left = true;            ///< on the left track
  bool idler = false;          ///< a raised idler, not a road wheel on the contact line
};

/// One figure of a data sheet as the manufacturer states it.
struct ClaimedFigure {
  std::string key;   ///< the figure, as rcvsim-bench proving-ground names it ("step_m")
  double value = 0;  ///< the value claimed, in the figure's unit
};

/// What a vehicle is said to do: a vehicle file's `[capabilities]`. The proving-ground bench
/// measures the same figures and fails where they differ by more than the tolerance.
struct Capabilities {
  std::vector<ClaimedFigure> claimed;  ///< the figures claimed, in data-sheet order
  double tolerance = 0.15;             ///< largest relative difference accepted (0.15: 15 %)
};

/// The keys of the data sheet's figures, in its order (also `[capabilities]`' keys).
const std::vector<std::string>& capabilityKeys();

/// The hull's underside rises at this angle from the end road wheels to its nose and tail
/// (deg), as a tracked hull's nose and tail plates do. A square edge at the 30 cm clearance met
/// the top edge of a 30 cm post head-on and held the rig there at full throttle (the stepfield
/// lane); the slope rides up onto it. 20 degrees keeps the nose's face below the spike's root.
inline constexpr double kHullEndRiseDeg = 20.0;

/// Geometry, mass, drive and friction of the rig. Everything has a sensible default.
struct TrackedVehicleSettings {
  std::string name = "MV-3 class";  ///< display name
  Capabilities capabilities;        ///< what the vehicle is said to do (none by default)

  // body
  double mass_kg = 5600.0;           ///< total mass including the wheels (kg)
  Vec3 hull_size = {3.2, 1.2, 0.9};  ///< chassis box between the tracks: length, width, height (m)
  double hull_bottom = 0.30;  ///< height of the hull's underside above the track contact line (m)
  double com_height = 0.55;   ///< centre of mass above the contact line (m)
  double com_forward = 0.15;  ///< centre of mass ahead of the middle (m): the front tools' weight

  // tracks and wheels
  double track_gauge = 1.6;         ///< distance between the tracks' centre lines (m)
  double track_width = 0.40;        ///< width of one track (m)
  int road_wheels_per_side = 6;     ///< road wheels on the ground per track
  double road_wheel_radius = 0.20;  ///< radius of a road-wheel sphere, track included (m)
  double road_wheel_pitch = 0.46;   ///< spacing between road-wheel centres (m)
  double wheel_mass_kg = 40.0;      ///< mass of one hinged wheel body (kg; HingeMotor only)
  double idler_radius = 0.22;       ///< radius of the front and rear idler spheres (m)
  double idler_lift = 0.14;         ///< idler's lowest point above the contact line (m)
  double idler_offset = 0.55;  ///< idler centre ahead of (behind) the first (last) road wheel (m)

  /// the track guides: keep thin obstacles out from between the wheels (none: bare wheels)
  std::optional<TrackGuard> guard = TrackGuard{};

  // drive
  DriveMode drive_mode = DriveMode::Belt;  ///< how the drive reaches the ground
  std::array<double, 2> gear_max_speed = {1.6,
                                          0.7};  ///< track speed at full throttle per gear (m/s)
  double steering_gain = 0.6;  ///< track-speed difference per unit steering (pivot: +-gain)
  std::array<double, 2> gear_max_force = {60000.0,
                                          110000.0};  ///< total tractive force limit per gear (N)
  double brake_force = 150000.0;  ///< total holding force with the handbrake (N)
  double rolling_resistance =
      0.04;  ///< rolling-resistance coefficient of the tracks (force / weight)

  // contact
  double track_friction = 0.8;  ///< friction of the wheels along the track (rubber on soil)
  double lateral_friction_scale = 0.45;  ///< sideways friction as a fraction of track_friction
  int solver_iterations = 5;             ///< constraint solver iterations per step

  // cameras: rear left, front left, front, front right, rear right, in the HUD's order
  std::vector<CameraMount> cameras = {
      {"rear_left", {-1.45, 0.55, 1.25}, -135.0, -8.0, 70.0},
      {"front_left", {1.45, 0.55, 1.25}, -45.0, -8.0, 70.0},
      {"front", {1.65, 0.0, 1.20}, 0.0, -10.0, 70.0},
      {"front_right", {1.45, -0.55, 1.25}, 45.0, -8.0, 70.0},
      {"rear_right", {-1.45, -0.55, 1.25}, 135.0, -8.0, 70.0},
  };

  /// Centre of mass in the chassis frame.
  Vec3 comOffset() const { return {com_forward, 0.0, com_height}; }
  /// Length of the track's ground contact, first to last road-wheel centre (m).
  double contactLength() const { return road_wheel_pitch * (road_wheels_per_side - 1); }
  /// Where the hull's underside starts to rise towards the nose and tail: over the end road
  /// wheels (m from the middle).
  double hullKnee() const { return std::min(contactLength() / 2, hull_size.x() / 2); }
  /// How high the underside has risen at the nose and tail (m): at kHullEndRiseDeg from the knee,
  /// at most half the hull's height.
  double hullEndRise() const {
    return std::min((hull_size.x() / 2 - hullKnee()) * std::tan(kHullEndRiseDeg * M_PI / 180),
                    hull_size.z() / 2);
  }
  /// Every wheel: the left track then the right, each from its front idler over the road wheels
  /// to its rear idler.
  std::vector<WheelPlace> wheelPlaces() const;
  /// The hull's outline in the chassis frame: a box whose underside rises from the knee to the
  /// nose and tail by hullEndRise(). The rig's hull is its convex hull, and so is the ray-cast
  /// reference's body.
  std::vector<Vec3> hullPoints() const;
  /// Roll at which the vehicle standing still tips over the outer edge of its lower track (deg):
  /// the centre of mass passes over that edge.
  double tipOverRollDeg() const {
    return std::atan2((track_gauge + track_width) / 2, com_height) * 180.0 / M_PI;
  }
  /// Pitch at which it tips over the end of its track contact nearer the centre of mass (deg).
  double tipOverPitchDeg() const {
    return std::atan2(contactLength() / 2 - std::abs(com_forward), com_height) * 180.0 / M_PI;
  }
  /// Every value out of its range or not finite, by field path (file left empty).
  std::vector<Error> rangeErrors() const;
  /// Values that are each in range but do not fit together, by field path.
  std::vector<Error> consistencyErrors() const;
  /// rangeErrors() then consistencyErrors(): what create() refuses.
  std::vector<Error> validate() const;
};

/// Largest vehicle file read: a page of text (the MV-3's is 3 KB).
inline constexpr size_t kMaxVehicleFileBytes = size_t(1) << 20;

/// Reads a vehicle file (TOML, at most kMaxVehicleFileBytes); keys absent from the file keep
/// their defaults.
Result<TrackedVehicleSettings> loadVehicleSettings(const std::string& path);
/// Parses vehicle TOML text; `source_name` is used in error messages.
Result<TrackedVehicleSettings> parseVehicleSettings(const std::string& text,
                                                    const std::string& source_name);

}  // namespace rcvsim
