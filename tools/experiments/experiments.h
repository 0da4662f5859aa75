// Standard manoeuvres on purpose-built ground: the acceptance tests assert on them and
// rcvsim-bench prints them, so both measure the same thing.
#pragma once

#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/event.h"
#include "rcvsim/scenario/simulation_def.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim {

/// Straight run on flat ground at full throttle.
struct StraightResult {
  double distance_m = 0;  ///< forward distance covered
  double drift_m = 0;     ///< largest sideways deviation from the start line
  double seconds = 0;     ///< time taken
  double top_speed = 0;   ///< highest forward speed (m/s)
};
/// Drives `distance` metres straight ahead from rest (gives up after `timeout` s).
StraightResult driveStraight(const TrackedVehicleSettings& vehicle, double distance,
                             double timeout = 30);

/// Pivot turn in place at full steering, zero throttle.
struct PivotResult {
  double seconds = 0;          ///< time to turn the angle (timeout when it didn't)
  double centre_shift_m = 0;   ///< how far the centre of mass moved meanwhile
  double peak_rate_deg_s = 0;  ///< highest yaw rate
  bool turned = false;         ///< whether it reached the angle in time
};
/// Pivots right by `angle_deg` from rest.
PivotResult pivotInPlace(const TrackedVehicleSettings& vehicle, double angle_deg,
                         double timeout = 20);

/// Steady turn at full throttle and partial steering.
struct TurnResult {
  double yaw_rate_deg_s = 0;  ///< mean yaw rate once steady
  double speed = 0;           ///< mean forward speed once steady (m/s)
  double radius_m = 0;        ///< speed / yaw rate
};
/// Drives a circle with the given steering for 8 s and measures its last 4 s.
TurnResult steadyTurn(const TrackedVehicleSettings& vehicle, double steering);

/// Crossing an obstacle from a standstill in front of it.
struct CrossingResult {
  bool crossed = false;   ///< the whole vehicle got past the obstacle
  double progress_m = 0;  ///< forward distance covered
  double seconds = 0;     ///< time taken (timeout when stuck)
};
/// Drives at a step `height` high, starting 1 m before it.
CrossingResult climbStep(const TrackedVehicleSettings& vehicle, double height, double timeout = 20);
/// Drives across `count` bars (`height` tall, `thickness` thick) spaced `spacing` apart,
/// perpendicular, from a standstill with the front idler touching the first bar.
CrossingResult crossBars(const TrackedVehicleSettings& vehicle, double height, double thickness,
                         double spacing, int count, double timeout = 20);

/// Standing on a slope.
struct SlopeHoldResult {
  double slide_m = 0;  ///< how far the chassis moved after settling
  double seconds = 0;  ///< how long it was watched
};
/// Parks on a `slope_deg` incline (nose uphill) with the handbrake for `seconds`.
SlopeHoldResult holdOnSlope(const TrackedVehicleSettings& vehicle, double slope_deg, bool handbrake,
                            double seconds = 10);

/// Climbing an incline from the flat onto a level plateau at its top (ASTM E2803's lane).
struct InclineResult {
  bool climbed = false;        ///< the whole vehicle reached the plateau
  bool reached_crest = false;  ///< the front idler got past the top of the ramp
  double progress_m = 0;       ///< forward distance covered
  double seconds = 0;          ///< time taken (timeout when it did not)
  double top_pitch_deg = 0;    ///< steepest nose-up pitch on the way
  double ramp_speed_mps = 0;   ///< forward speed as the chassis passed 60 % of the ramp's run
};
/// Drives in `gear` at full throttle up a `slope_deg` ramp of `friction` rising `rise` metres,
/// from 1 m before its foot, onto the plateau beyond.
InclineResult climbIncline(const TrackedVehicleSettings& vehicle, double slope_deg, double friction,
                           Gear gear = Gear::Low, double rise = 1.2, double timeout = 40);

/// Crossing a gap between two raised platforms (ASTM E2801).
struct GapResult {
  bool crossed = false;  ///< the whole vehicle reached the far platform
  bool fell_in = false;  ///< the chassis dropped into the gap
  double seconds = 0;    ///< time taken
};
/// Drives across a `width` trench 1.5 m deep, from a standstill 0.5 m before it.
GapResult crossGap(const TrackedVehicleSettings& vehicle, double width, double timeout = 20);

/// Standing across a side slope.
struct SideSlopeResult {
  bool tipped = false;  ///< rolled past 60 degrees
  double roll_deg = 0;  ///< largest roll seen
  double slide_m = 0;   ///< how far it slid down the slope
};
/// Parks across a `slope_deg` slope (its left side uphill) for `seconds`.
SideSlopeResult standOnSideSlope(const TrackedVehicleSettings& vehicle, double slope_deg,
                                 double seconds = 6);

/// Accelerating from rest and braking from top speed on the flat.
struct SpeedResult {
  double top_speed = 0;     ///< steady forward speed at full throttle (m/s)
  double time_to_90_s = 0;  ///< from rest to 90 % of it (s)
  double braking_m = 0;     ///< coasting to a stop with the throttle released (m)
  double braking_s = 0;     ///< how long that took (s)
};
/// Full throttle in `gear` for 8 s, then the throttle released until the vehicle stops.
SpeedResult accelerateAndStop(const TrackedVehicleSettings& vehicle, Gear gear);

/// Towing a sled (ASTM E2830) on the flat.
struct SledResult {
  bool pulled = false;   ///< over the last 5 s the sled kept at least half the low gear's speed
  double moved_m = 0;    ///< how far the sled went
  double pull_n = 0;     ///< mean rope pull over the last 5 s (N)
  double speed_mps = 0;  ///< the sled's mean speed over the last 5 s
};
/// Ties the rope to a `mass_kg` sled (a 2 m by 1.2 m crate) behind the vehicle and pulls at full
/// throttle in the low gear for 20 s.
SledResult towSled(const TrackedVehicleSettings& vehicle, double mass_kg);

/// A proving-ground lane driven by the committed lane driver.
struct LaneRun {
  int repetitions = 0;                  ///< clean repetitions (repeat_lane)
  int faults = 0;                       ///< repetitions a fault voided
  double mean_repetition_s = 0;         ///< mean time of a clean repetition (s); 0 when none
  double seconds = 0;                   ///< how long it was driven (s)
  bool stalled = false;                 ///< stopped because the vehicle no longer got anywhere
  RunState result = RunState::Running;  ///< how the scenario stood at the end
  std::vector<double> time, x, y, z, pitch_deg, roll_deg, speed;  ///< the chassis, every 0.1 s
};
/// The rig on five road wheels a side over the same track contact length.
TrackedVehicleSettings fiveWheelVariant(const TrackedVehicleSettings& vehicle);
/// The paper's rig: the same vehicle with each wheel its own body on a motored hinge.
TrackedVehicleSettings hingedVariant(const TrackedVehicleSettings& vehicle);

/// Which vehicle a lane is driven with.
enum class LaneRig {
  SphereWheels,  ///< the rig, in the simulation, with `def.vehicle`'s settings
  Raycast,       ///< Bullet's ray-cast vehicle of the same mass and wheel layout (no tools)
};
/// Drives `def`'s first repeat_lane objective with a waypoint driver, in the low gear (a loop, at
/// speed, in the normal one): along the lane's points to its end and, out and back, back again,
/// turning on the spot at the ends; until the repetitions asked for are done (or `repetitions` of
/// them, when that is less), the run ends, `seconds` pass, or the vehicle has neither moved 0.3 m
/// nor turned 10 degrees in 15 s.
LaneRun driveLane(const SimulationDef& def, int repetitions, double seconds,
                  LaneRig rig = LaneRig::SphereWheels);

/// Drives `def`'s first tow_into_zone objective with the rig, in the low gear: turns to face the
/// zone, backs up to the sled until the rope reaches it, ties it and pulls it into the zone;
/// until that is met, the run ends, `seconds` pass or the vehicle stalls as in driveLane. One
/// repetition when the sled got there (its time: when the objective was met).
LaneRun driveTowLane(const SimulationDef& def, double seconds);

/// A front wheel's trace over a step (the paper's Fig. 3).
struct WheelTrace {
  std::vector<double> time, x, z;  ///< front wheel centre per step
  std::vector<double> body_z;      ///< chassis centre of mass height per step
  std::vector<Vec3> body_v;        ///< chassis centre of mass velocity per step (m/s)
  std::vector<Vec3> camera_v;      ///< the operator's front camera's velocity per step (m/s)
  double max_step_dz_mm = 0;       ///< largest height change between consecutive steps
  double peak_wheel_accel = 0;     ///< largest vertical acceleration of the wheel (m/s^2)
  double peak_body_accel = 0;      ///< largest vertical acceleration of the body (m/s^2)
  /// the largest acceleration of the chassis and of the front camera (m/s^2, the magnitude of
  /// the change of velocity, which the camera's picture shows): over one step, and over 25 ms,
  /// as a person or a camera's stabiliser smooths a jolt
  double body_jolt = 0, body_jolt_25ms = 0, camera_jolt = 0, camera_jolt_25ms = 0;
  bool crossed = false;  ///< got over the step
};
/// Drives the sphere rig at `speed` over a `height` step and records its front road wheel.
WheelTrace traceSphereRigOverStep(const TrackedVehicleSettings& vehicle, double speed,
                                  double height, double step_hz = 240);
/// The same with Bullet's btRaycastVehicle set up as a near-rigid vehicle of the same mass.
WheelTrace traceRaycastOverStep(const TrackedVehicleSettings& vehicle, double speed, double height,
                                double step_hz = 240);

}  // namespace rcvsim
