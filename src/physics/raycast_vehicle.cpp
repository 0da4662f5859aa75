#include "rcvsim/physics/raycast_vehicle.h"

#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

#include "bullet_world.h"

namespace rcvsim {

struct RaycastVehicle::Impl {
  PhysicsWorld& physics;
  BodyId chassis;
  std::unique_ptr<btDefaultVehicleRaycaster> raycaster;
  std::unique_ptr<btRaycastVehicle> vehicle;
};

namespace {

// the chassis' outline, its faces where the points put them
BodyId createChassis(PhysicsWorld& physics, const RaycastVehicleDef& def) {
  return physics.createBody(def.chassis,
                            physics.addShape(hullShape(def.chassis_outline, kThinHullMargin)));
}

}  // namespace

RaycastVehicle::RaycastVehicle(PhysicsWorld& physics, const RaycastVehicleDef& def)
    : impl_(new Impl{physics, createChassis(physics, def), nullptr, nullptr}) {
  PhysicsWorld::Impl& world = bulletWorld(physics);
  btRaycastVehicle::btVehicleTuning tuning;
  tuning.m_suspensionStiffness = def.stiffness;
  tuning.m_suspensionDamping = def.damping;
  tuning.m_suspensionCompression = def.compression;
  tuning.m_maxSuspensionTravelCm = def.max_travel_cm;
  tuning.m_frictionSlip = def.friction_slip;
  tuning.m_maxSuspensionForce = def.max_suspension_force;
  impl_->raycaster = std::make_unique<btDefaultVehicleRaycaster>(&world.world);
  impl_->vehicle = std::make_unique<btRaycastVehicle>(tuning, world.live(impl_->chassis),
                                                      impl_->raycaster.get());
  impl_->vehicle->setCoordinateSystem(1, 2, 0);  // right y, up z, forward x
  world.world.addAction(impl_->vehicle.get());
  for (const RaycastVehicleDef::Wheel& w : def.wheels) {
    btWheelInfo& wheel =
        impl_->vehicle->addWheel(toBt(w.connection), btVector3(0, 0, -1), btVector3(0, -1, 0),
                                 def.rest_length, w.radius, tuning, w.front);
    wheel.m_rollInfluence = def.roll_influence;
  }
}

RaycastVehicle::~RaycastVehicle() {
  bulletWorld(impl_->physics).world.removeAction(impl_->vehicle.get());
  impl_->physics.destroyBody(impl_->chassis);
}

void RaycastVehicle::setEngineForce(double per_wheel) {
  for (int i = 0; i < impl_->vehicle->getNumWheels(); ++i) setWheelForce(i, per_wheel);
}

void RaycastVehicle::setWheelForce(int wheel, double force) {
  RCVSIM_ASSERT(wheel >= 0 && wheel < wheelCount(), "no such wheel");
  impl_->vehicle->applyEngineForce(force, wheel);
}

double RaycastVehicle::forwardSpeed() const {
  return impl_->vehicle->getCurrentSpeedKmHour() / 3.6;
}

Vec3 RaycastVehicle::wheelPosition(int wheel) const {
  impl_->vehicle->updateWheelTransform(wheel, false);
  return fromBt(impl_->vehicle->getWheelInfo(wheel).m_worldTransform.getOrigin());
}

int RaycastVehicle::wheelCount() const {
  return impl_->vehicle->getNumWheels();
}

BodyId RaycastVehicle::chassis() const {
  return impl_->chassis;
}

}  // namespace rcvsim
