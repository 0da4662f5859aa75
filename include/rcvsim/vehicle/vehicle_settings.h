// Every parameter of the tracked-vehicle rig, with MV-3-like defaults (Jolt-style Settings).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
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

/// What keeps thin obstacles out from between the wheels, one convex shape per track. With
/// belts it is the track's lower run, a part of the belt (see tracked_vehicle.cpp); with hinged
/// wheels the paper's cuboid between the end road wheels, with no friction.
struct TrackGuard {
  double clearance = 0.03;  ///< underside above the contact line (m)
  double height = 0.18;     ///< height of the slide (m)
  /// Friction of the hinged rig's cuboid against what it slides on: the paper's has none, "to
  /// reduce the energy loss" of a drive through the wheels alone.
  double friction = 0.0;
};

/// The engine's full-load torque against its speed, from the figures an engine's data sheet
/// gives. A diesel's all-speed governor holds the speed the throttle asks for with up to this
/// torque, and lets none through above the governed speed.
struct EngineSettings {
  double peak_torque_nm = 400.0;    ///< the most torque (N m) ...
  double peak_torque_rpm = 1400.0;  ///< ... up to this speed, the drive slipping below idle (rpm)
  double rated_power_kw = 75.0;     ///< the rated power (kW) ...
  double rated_rpm = 2200.0;        ///< ... at this speed, the torque falling straight to it (rpm)
  double governed_rpm = 2400.0;     ///< high idle: the torque falls straight to none here (rpm)

  /// Full-load torque at `rpm` (N m).
  double torqueAt(double rpm) const;
  /// The torque at the rated speed (N m).
  double ratedTorque() const { return rated_power_kw * 1000.0 / (rated_rpm * M_PI / 30.0); }
};

/// From the engine to the tracks: a ratio per gear and the sprockets that pull the tracks.
struct TransmissionSettings {
  std::array<double, 2> ratios = {39.3, 89.8};  ///< engine turns per sprocket turn: normal, low
  double sprocket_radius = 0.25;                ///< to the track's pitch line (m)
  double efficiency = 0.8;                      ///< of the whole drive, engine to track
};

/// What the drive asks of one track for the next step.
struct TrackDrive {
  double speed = 0.0;      ///< the track speed the governor holds (m/s)
  double max_force = 0.0;  ///< the most the track pulls with towards it (N): T / r of its sprocket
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
  EngineSettings engine;                   ///< the engine's torque curve
  TransmissionSettings transmission;       ///< gears and sprockets
  double steering_gain = 0.6;     ///< track-speed difference per unit steering (pivot: +-gain)
  double brake_force = 150000.0;  ///< total holding force with the handbrake (N)
  double rolling_resistance =
      0.04;  ///< rolling-resistance coefficient of the tracks (force / weight)

  // contact
  double track_friction = 0.8;  ///< friction of the wheels along the track (rubber on soil)
  double lateral_friction_scale = 0.45;  ///< sideways friction as a fraction of track_friction
  double track_stiffness =
      1e6;  ///< the track's rubber under a belt's contact point (N/m); 0: rigid
  double track_damping = 15000;  ///< the rubber's damping at a contact point (N s/m)
  int solver_iterations = 5;     ///< constraint solver iterations per step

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
  /// Track speed at the governed engine speed in a gear (m/s): its top speed with no load.
  double gearTopSpeed(Gear gear) const;
  /// The pull of both tracks together at the engine's peak torque in a gear (N).
  double gearPeakForce(Gear gear) const;
  /// What the drive asks of each track (left, right) for `control` while the tracks run over
  /// the ground at `ground_speeds` (m/s, forward +). The engine turns with the faster track; each
  /// track gets its share of the engine's torque at that speed, steering splitting it between
  /// them (a pivot counter-rotates them), and pulls with T / r up to the speed its share of the
  /// throttle asks for; a track running ahead of that speed is held back with the peak torque's
  /// pull. The handbrake holds both tracks at rest with the brake's force.
  std::array<TrackDrive, 2> trackDrives(const ControlFrame& control,
                                        const std::array<double, 2>& ground_speeds) const;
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
