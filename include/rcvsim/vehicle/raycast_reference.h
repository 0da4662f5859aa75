// Bullet's btRaycastVehicle as a near-rigid stand-in for the rig, for the track-collision
// experiment (the paper's Fig. 3). Not used for driving.
#pragma once

#include <memory>

#include "rcvsim/physics/physics_world.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim {

/// A ray-cast vehicle with the rig's mass and road-wheel positions and a very stiff suspension.
class RaycastReferenceVehicle {
 public:
  /// Builds it at `spawn` (origin on the contact line, like the rig).
  RaycastReferenceVehicle(PhysicsWorld& physics, const TrackedVehicleSettings& settings,
                          const Pose& spawn);
  ~RaycastReferenceVehicle();
  RaycastReferenceVehicle(const RaycastReferenceVehicle&) = delete;
  RaycastReferenceVehicle& operator=(const RaycastReferenceVehicle&) = delete;

  /// Holds `target_speed` (m/s) with a force-limited speed controller for the next step.
  void drive(double target_speed);
  /// World position of the front left wheel's centre, as the ray cast places it.
  Vec3 frontWheelPosition() const;
  /// Chassis centre-of-mass pose.
  Pose chassisPose() const;
  /// Chassis centre-of-mass velocity (m/s).
  Vec3 velocity() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
