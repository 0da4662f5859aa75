#include "rcvsim/vehicle/raycast_reference.h"

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

#include "bullet_world.h"

namespace rcvsim {

struct RaycastReferenceVehicle::Impl {
  PhysicsWorld& physics;
  TrackedVehicleSettings settings;
  BodyId chassis;
  std::unique_ptr<btDefaultVehicleRaycaster> raycaster;
  std::unique_ptr<btRaycastVehicle> vehicle;
};

namespace {
// Suspension stiffness in Bullet's units (per unit chassis mass): with twelve wheels the
// static sag is g / (12 * 100) = 8 mm, as near rigid as the ray-cast model stays stable at.
constexpr double kStiffness = 100.0;
constexpr double kRestLength = 0.10;
}  // namespace

RaycastReferenceVehicle::RaycastReferenceVehicle(PhysicsWorld& physics,
                                                 const TrackedVehicleSettings& settings,
                                                 const Pose& spawn)
    : impl_(new Impl{physics, settings, {}, nullptr, nullptr}) {
  const TrackedVehicleSettings& s = settings;
  BodyDef def;
  def.role = BodyRole::Chassis;
  def.mass = s.mass_kg;
  def.allow_sleep = false;
  def.group = kGroupVehicle;
  def.mask = kGroupStatic | kGroupDynamic;
  def.pose = {spawn.transformPoint(s.comOffset()), spawn.orientation};
  const double length = s.contactLength() + 2 * (s.idler_offset + s.idler_radius);
  impl_->chassis =
      physics.createBox(def, Vec3(length / 2, (s.track_gauge + s.track_width) / 2, 0.3));
  auto& world = physics.impl().world;
  btRigidBody* body = physics.impl().rigidBody(impl_->chassis);
  impl_->raycaster = std::make_unique<btDefaultVehicleRaycaster>(&world);
  btRaycastVehicle::btVehicleTuning tuning;
  tuning.m_suspensionStiffness = kStiffness;
  tuning.m_suspensionDamping = 4.0;
  tuning.m_suspensionCompression = 4.0;
  tuning.m_maxSuspensionTravelCm = 5.0;
  tuning.m_frictionSlip = 2.0;
  tuning.m_maxSuspensionForce = 1e7;  // the default 6 kN cannot carry a 5.6 t body on 12 wheels
  impl_->vehicle = std::make_unique<btRaycastVehicle>(tuning, body, impl_->raycaster.get());
  impl_->vehicle->setCoordinateSystem(1, 2, 0);
  world.addAction(impl_->vehicle.get());
  const double sag = 9.81 / (2 * s.road_wheels_per_side * kStiffness);
  const double first_x = 0.5 * s.contactLength();
  for (double side : {0.5, -0.5}) {
    for (int i = 0; i < s.road_wheels_per_side; ++i) {
      const btVector3 connection = toBt(Vec3(first_x - i * s.road_wheel_pitch, side * s.track_gauge,
                                             s.road_wheel_radius + kRestLength - sag) -
                                        s.comOffset());
      btWheelInfo& wheel =
          impl_->vehicle->addWheel(connection, btVector3(0, 0, -1), btVector3(0, -1, 0),
                                   kRestLength, s.road_wheel_radius, tuning, i == 0);
      wheel.m_rollInfluence = 0.1;
    }
  }
}

RaycastReferenceVehicle::~RaycastReferenceVehicle() {
  impl_->physics.impl().world.removeAction(impl_->vehicle.get());
  impl_->physics.destroyBody(impl_->chassis);
}

void RaycastReferenceVehicle::drive(double target_speed) {
  const TrackedVehicleSettings& s = impl_->settings;
  const double speed = impl_->vehicle->getCurrentSpeedKmHour() / 3.6;
  // a stiff proportional speed controller within the normal gear's force, spread over the wheels
  const double force = std::clamp((target_speed - speed) * s.mass_kg * 4.0, -s.gear_max_force[0],
                                  s.gear_max_force[0]);
  for (int i = 0; i < impl_->vehicle->getNumWheels(); ++i)
    impl_->vehicle->applyEngineForce(force / impl_->vehicle->getNumWheels(), i);
}

Vec3 RaycastReferenceVehicle::frontWheelPosition() const {
  impl_->vehicle->updateWheelTransform(0, false);
  return fromBt(impl_->vehicle->getWheelInfo(0).m_worldTransform.getOrigin());
}

Pose RaycastReferenceVehicle::chassisPose() const {
  return impl_->physics.pose(impl_->chassis);
}

Vec3 RaycastReferenceVehicle::velocity() const {
  return impl_->physics.linearVelocity(impl_->chassis);
}

}  // namespace rcvsim
