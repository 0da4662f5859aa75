// The tracked-vehicle rig: sphere wheels and the tracks' lower runs under a belt per track (or
// each wheel on its own hinge, between frictionless cuboid guards), driven by the engine's torque
// through its gears, differentially; built through the physics API only.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/event.h"
#include "rcvsim/core/result.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim {

/// Left or right track.
enum class Side { Left = 0, Right = 1 };

/// The physics settings the rig needs from the world it is built in (solver iterations, and
/// two friction directions with a randomised constraint order; see tracked_vehicle.cpp).
PhysicsSettings rigPhysicsSettings(const TrackedVehicleSettings& settings);

/// A rig built in a PhysicsWorld from settings; it owns its bodies' lifetime in that world.
class TrackedVehicle {
 public:
  /// Builds the rig at `spawn` (chassis frame: origin on the track contact line, x forward).
  /// Fails on settings out of range or inconsistent, and on a world not created with
  /// rigPhysicsSettings(settings).
  static Result<std::unique_ptr<TrackedVehicle>> create(PhysicsWorld& physics,
                                                        const TrackedVehicleSettings& settings,
                                                        const Pose& spawn,
                                                        const FittedTools& tools = {});
  ~TrackedVehicle();
  TrackedVehicle(const TrackedVehicle&) = delete;
  TrackedVehicle& operator=(const TrackedVehicle&) = delete;

  /// Sets motors, brakes and rolling resistance for the next physics step of `dt` seconds.
  void applyControls(const ControlFrame& control, double dt);
  /// The share of its gear's drive force each track (left, right) gets from now on: 1 whole, 0
  /// none (it rolls free); faults the instructor triggers. The brakes keep their force.
  void setDriveShare(const std::array<double, 2>& share) { drive_share_ = share; }
  /// Puts the rig at rest at `pose` (used by the stability guard).
  void resetTo(const Pose& pose);

  /// Chassis frame: origin on the contact line under the centre, x forward, z up.
  Pose chassisPose() const;
  /// Velocity of the chassis centre of mass (m/s).
  Vec3 velocity() const;
  /// Speed along the chassis' forward axis (m/s).
  double forwardSpeed() const;
  /// Yaw rate about world z (rad/s, positive = turning left).
  double yawRate() const;
  /// Mean surface speed of one track from its wheels' spin (m/s).
  double trackSpeed(Side side) const;
  /// World position of the front road wheel's centre on the left track.
  Vec3 frontWheelPosition() const;
  /// Every wheel's pose: left side then right, each front idler, road wheels, rear idler.
  std::vector<Pose> wheelPoses() const;
  /// Fills the vehicle part of a snapshot.
  void fillSnapshot(VehicleSnapshot& out) const;
  /// Whether a body belongs to the rig.
  bool owns(BodyId id) const;
  /// The part of the rig a contact on `body` (compound child `child`) touches; None if not ours.
  VehiclePart partAt(BodyId body, int child) const;
  /// The chassis body.
  BodyId chassis() const { return bodies_.front(); }
  /// The chassis and every wheel body.
  const std::vector<BodyId>& bodies() const { return bodies_; }
  /// The settings the rig was built from.
  const TrackedVehicleSettings& settings() const { return settings_; }
  /// Where a carried load sits, in the chassis frame (on the rear deck).
  Vec3 carrySocket() const;
  /// The tow eye at the rear, in the chassis frame.
  Vec3 towAnchor() const;
  /// The control frame applied last.
  const ControlFrame& lastControl() const { return last_control_; }

 private:
  struct Wheel {
    BodyId body;
    Side side;
    double radius;
    Vec3 offset;  ///< centre in the chassis frame
    JointId hinge;
    int child;  ///< the chassis compound's child it is with belts, -1 with hinges
  };
  TrackedVehicle(PhysicsWorld& physics, const TrackedVehicleSettings& settings);
  void buildChassis(const Pose& spawn, const FittedTools& tools);
  ShapeInfo chassisShape(const FittedTools& tools);
  /// gives a wheel its own body on a hinge
  void addWheelBody(Wheel& wheel, const Pose& spawn);
  /// a wheel's pose, its own body's or, in the chassis, at `chassis` (chassisPose()) turned by
  /// its belt's travel
  Pose wheelPose(const Wheel& wheel, const Pose& chassis) const;
  /// `loads`: each wheel's normal impulse in the last step, in wheels_ order
  void driveWheels(const ControlFrame& control, double dt, const std::vector<double>& loads);
  Vec3 trackArm(Side side) const;
  double groundSpeed(Side side) const;
  /// `ground_speeds`: each track's groundSpeed() this step
  void applyRollingResistance(const std::array<bool, 2>& side_grounded,
                              const std::array<double, 2>& ground_speeds);

  PhysicsWorld& physics_;
  TrackedVehicleSettings settings_;
  std::vector<BodyId> bodies_;
  std::vector<Wheel> wheels_;
  double chassis_mass_ = 0;
  uint32_t guard_children_ = 0;  ///< a bit per guard child index of the chassis compound
  uint32_t wheel_children_ = 0;  ///< a bit per wheel child index, with belts
  std::array<BeltId, 2> belts_;  ///< left and right track's belt, with belts
  std::array<double, 2> belt_travel_ = {0, 0};   ///< how far each belt has run (m)
  int guard_child_[2] = {-1, -1};                ///< the left and right guard's child index
  std::array<double, 2> track_target_ = {0, 0};  ///< each track's speed, from the drive (m/s)
  std::array<double, 2> track_force_ = {0, 0};   ///< the most each track pulls with (N)
  int spike_child_ = -1;   ///< compound child of the spike, -1 when none is fitted
  int shield_child_ = -1;  ///< compound child of the shield, -1 when none is fitted
  std::array<double, 2> drive_share_ = {1.0, 1.0};  ///< see setDriveShare
  ControlFrame last_control_;
};

}  // namespace rcvsim
