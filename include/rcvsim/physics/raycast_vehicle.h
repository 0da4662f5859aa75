// Bullet's ray-cast vehicle behind the physics API: a body held up by one ray and spring per
// wheel. Only the comparison experiments use it (the rig is the sphere-wheel vehicle); it is a
// target of its own, rcvsim_raycast_vehicle, which the simulator does not link.
#pragma once

#include <memory>
#include <vector>

#include "rcvsim/physics/physics_world.h"

namespace rcvsim {

/// How to build a ray-cast vehicle (units as Bullet's btRaycastVehicle::btVehicleTuning).
struct RaycastVehicleDef {
  /// One wheel's ray.
  struct Wheel {
    Vec3 connection = Vec3::Zero();  ///< where the ray starts, in the chassis frame (m)
    double radius = 0.3;             ///< wheel radius (m)
    bool front = false;              ///< a steered wheel in Bullet's sense
  };
  BodyDef chassis;                       ///< the chassis body
  std::vector<Vec3> chassis_outline;     ///< its convex outline in the chassis frame (m)
  std::vector<Wheel> wheels;             ///< the wheels
  double rest_length = 0.1;              ///< suspension rest length (m)
  double stiffness = 5.88;               ///< suspension stiffness per unit chassis mass
  double damping = 0.88;                 ///< suspension damping
  double compression = 0.83;             ///< suspension compression damping
  double max_travel_cm = 500.0;          ///< suspension travel (cm)
  double friction_slip = 10.5;           ///< tyre friction slip
  double max_suspension_force = 6000.0;  ///< largest spring force per wheel (N)
  double roll_influence = 1.0;           ///< how much the wheels' forces roll the chassis
};

/// A ray-cast vehicle in a PhysicsWorld; it owns its chassis body there.
class RaycastVehicle {
 public:
  /// Builds it; asserts that the world outlives it.
  RaycastVehicle(PhysicsWorld& physics, const RaycastVehicleDef& def);
  ~RaycastVehicle();
  RaycastVehicle(const RaycastVehicle&) = delete;
  RaycastVehicle& operator=(const RaycastVehicle&) = delete;

  /// Drives every wheel with this force for the next step (N per wheel).
  void setEngineForce(double per_wheel);
  /// Drives one wheel with this force for the next step (N).
  void setWheelForce(int wheel, double force);
  /// Speed along the chassis' forward axis (m/s).
  double forwardSpeed() const;
  /// World position of a wheel's centre, as the ray places it.
  Vec3 wheelPosition(int wheel) const;
  /// Number of wheels.
  int wheelCount() const;
  /// The chassis body.
  BodyId chassis() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
