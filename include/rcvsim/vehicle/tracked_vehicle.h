// The tracked-vehicle rig: sphere wheels on hinges, frictionless track guards, differential drive.
#pragma once

#include <memory>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/sim/snapshot.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim {

/// Left or right track.
enum class Side { Left = 0, Right = 1 };

/// Contacts between the guard cuboids and the world, read from the current contact manifolds.
struct GuardContactReport {
  int guard_contacts = 0;         ///< contact points on a guard child
  double max_guard_friction = 0;  ///< largest combined friction among them
  int other_contacts = 0;         ///< contact points on the hull child
};

/// A rig built in a PhysicsWorld from settings; it owns its bodies' lifetime in that world.
class TrackedVehicle {
 public:
  /// Builds the rig at `spawn` (chassis frame: origin on the track contact line, x forward).
  TrackedVehicle(PhysicsWorld& physics, const TrackedVehicleSettings& settings, const Pose& spawn,
                 const FittedTools& tools = {});
  ~TrackedVehicle();
  TrackedVehicle(const TrackedVehicle&) = delete;
  TrackedVehicle& operator=(const TrackedVehicle&) = delete;

  /// Sets motors, brakes and rolling resistance for the next physics step of `dt` seconds.
  void applyControls(const ControlFrame& control, double dt);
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
  /// The chassis body.
  BodyId chassis() const { return bodies_.front(); }
  /// The chassis and every wheel body.
  const std::vector<BodyId>& bodies() const { return bodies_; }
  /// The settings the rig was built from.
  const TrackedVehicleSettings& settings() const { return settings_; }
  /// Contacts on the guard cuboids right now (for the frictionless-guard test).
  GuardContactReport guardContacts() const;
  /// Compound child index of the spike on the chassis, -1 when none is fitted.
  int spikeChild() const { return spike_child_; }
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
    void* hinge;  ///< btHingeConstraint*, owned by the physics world
  };
  void buildChassis(const Pose& spawn, const FittedTools& tools);
  void addWheel(Side side, const Vec3& offset, double radius, const Pose& spawn);
  std::vector<bool> wheelsInContact() const;

  PhysicsWorld& physics_;
  TrackedVehicleSettings settings_;
  std::vector<BodyId> bodies_;
  std::vector<Wheel> wheels_;
  double chassis_mass_ = 0;
  int guard_children_ = 0;
  int spike_child_ = -1;  ///< a bit per guard child index of the chassis compound
  ControlFrame last_control_;
};

}  // namespace rcvsim
