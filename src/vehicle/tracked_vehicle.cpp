// The rig follows the paper's section III. Choices below were measured with `rcvsim-bench rig`
// (pivot rate, straight-line drift, step and bar crossing, step time); see that tool's table.
//
// - Drive: a velocity motor on each wheel hinge, all wheels of a side sharing one target surface
//   speed, with a torque limit per gear. This is what a track does (it couples its wheels), and it
//   holds the vehicle still at zero throttle like a hydrostatic drive. Applied torque per wheel
//   (DriveMode::AppliedTorque, kept for that comparison) lets unloaded wheels spin up on their
//   own, drifts more on a straight line and needs a speed governor of its own.
// - Figures (rcvsim-bench rig, defaults): 10 m straight drifts under 1 mm; a 90 degree pivot
//   takes 2.0 s at up to 55 deg/s with the centre of mass moving 4 cm; half steering at full
//   throttle turns at 13 deg/s; the 20 cm step takes 4.6 s, the bar field 6.8 s. Isotropic
//   friction pivots at 38 deg/s and turns at 7 deg/s; applied torque barely turns (3.5 deg/s)
//   and neither climbs the step nor crosses the bars.
// - Solver: 5 iterations behave as 10 and 20 do in every manoeuvre above, for 54 us a step
//   against 69 and 99 us (same run, machine shared).
// - Friction: anisotropic friction on the wheel spheres (full along the track, a fraction across
//   it) with two friction directions in the solver. With isotropic friction the rig pivots far
//   slower than a real tracked vehicle: the sideways scrubbing of the long track dominates.
// - Rolling resistance: a force per track against its ground speed, proportional to the weight
//   (Bullet's rolling friction on spheres is not a physical model of a track).
#include "rcvsim/vehicle/tracked_vehicle.h"

#include <cmath>

#include "bullet_world.h"

namespace rcvsim {

namespace {

btVector3 lateralAxis() {
  return btVector3(0, 1, 0);
}

// Bullet scales a shape's contact-breaking distance with its size: for a 4 m chassis that is
// ~4 cm, which reaches under the guards' 3 cm clearance and makes every step test them against
// the ground triangles below (most of the rig's step time). The plain 2 cm default keeps them
// clear on level ground; they still collide wherever the ground rises to meet them.
class ChassisShape : public btCompoundShape {
 public:
  btScalar getContactBreakingThreshold(btScalar threshold) const override { return threshold; }
};

}  // namespace

TrackedVehicle::TrackedVehicle(PhysicsWorld& physics, const TrackedVehicleSettings& settings,
                               const Pose& spawn, const FittedTools& tools)
    : physics_(physics), settings_(settings) {
  physics_.impl().world.getSolverInfo().m_numIterations = settings.solver_iterations;
  // two friction directions let the anisotropic scaling act across the track as well as along
  // it; a randomised (seeded, so still deterministic) constraint order removes the sideways
  // creep a fixed Gauss-Seidel order gives a pivot turn (measured: 0.18 m -> 0.01 m per 90 deg)
  physics_.impl().world.getSolverInfo().m_solverMode |=
      SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_RANDMIZE_ORDER;
  buildChassis(spawn, tools);
  const TrackedVehicleSettings& s = settings_;
  const double first_x = 0.5 * s.contactLength();
  for (Side side : {Side::Left, Side::Right}) {
    const double y = (side == Side::Left ? 0.5 : -0.5) * s.track_gauge;
    addWheel(side, Vec3(first_x + s.idler_offset, y, s.idler_lift + s.idler_radius), s.idler_radius,
             spawn);
    for (int i = 0; i < s.road_wheels_per_side; ++i)
      addWheel(side, Vec3(first_x - i * s.road_wheel_pitch, y, s.road_wheel_radius),
               s.road_wheel_radius, spawn);
    addWheel(side, Vec3(-first_x - s.idler_offset, y, s.idler_lift + s.idler_radius),
             s.idler_radius, spawn);
  }
}

TrackedVehicle::~TrackedVehicle() {
  for (auto it = bodies_.rbegin(); it != bodies_.rend(); ++it) physics_.destroyBody(*it);
}

void TrackedVehicle::buildChassis(const Pose& spawn, const FittedTools& tools) {
  const TrackedVehicleSettings& s = settings_;
  const int wheel_count = 2 * (s.road_wheels_per_side + 2);
  chassis_mass_ = s.mass_kg - wheel_count * s.wheel_mass_kg;
  const btVector3 com = toBt(s.comOffset());

  auto compound = std::make_unique<ChassisShape>();
  std::vector<std::unique_ptr<btCollisionShape>> children;
  auto hull = std::make_unique<btBoxShape>(toBt(s.hull_size / 2));
  compound->addChildShape(btTransform(btQuaternion::getIdentity(),
                                      btVector3(0, 0, s.hull_bottom + s.hull_size.z() / 2) - com),
                          hull.get());
  children.push_back(std::move(hull));

  int guard_bits = 0;
  if (s.guard_enabled) {
    // one convex guard per track: flat just above the contact line between the road wheels,
    // rising along the track line to the raised idlers so it can slide onto obstacles
    const double first_x = 0.5 * s.contactLength(), idler_x = first_x + s.idler_offset;
    const double c = s.guard_clearance, lift = s.idler_lift + c, top = lift + s.guard_height;
    const double half_width = 0.45 * s.track_width;
    const double profile[][2] = {{-idler_x, lift}, {-first_x, c},  {first_x, c},
                                 {idler_x, lift},  {idler_x, top}, {-idler_x, top}};
    for (double side : {0.5, -0.5}) {
      auto guard = std::make_unique<btConvexHullShape>();
      for (const auto& p : profile)
        for (double dy : {-half_width, half_width})
          guard->addPoint(btVector3(p[0], side * s.track_gauge + dy, p[1]) - com, false);
      guard->recalcLocalAabb();
      guard->setMargin(0.005);
      guard_bits |= 1 << compound->getNumChildShapes();
      guard_children_ = guard_bits;
      compound->addChildShape(btTransform::getIdentity(), guard.get());
      children.push_back(std::move(guard));
    }
  }

  const double hull_top = s.hull_bottom + s.hull_size.z();
  if (tools.spike) {
    // a pointed ram ahead of the hull at bumper height, as in the model: a contact through it
    // concentrates the load on a small area (see the simulation's break rule)
    auto spike = std::make_unique<btConvexHullShape>();
    const double front = s.hull_size.x() / 2, z = 0.60, r = 0.10;
    for (double dy : {-r, r})
      for (double dz : {-r, r}) spike->addPoint(btVector3(front, dy, z + dz) - com, false);
    spike->addPoint(btVector3(front + 0.9, 0, z) - com, false);
    spike->recalcLocalAabb();
    spike->setMargin(0.005);
    spike_child_ = compound->getNumChildShapes();
    compound->addChildShape(btTransform::getIdentity(), spike.get());
    children.push_back(std::move(spike));
  }
  if (tools.shield) {
    // an armour plate standing across the deck in front of the carried load
    auto shield = std::make_unique<btBoxShape>(btVector3(0.03, s.hull_size.y() / 2, 0.30));
    compound->addChildShape(
        btTransform(btQuaternion::getIdentity(), btVector3(-0.25, 0, hull_top + 0.30) - com),
        shield.get());
    children.push_back(std::move(shield));
  }

  BodyDef def;
  def.role = BodyRole::Chassis;
  def.mass = chassis_mass_;
  def.friction = s.track_friction;
  def.allow_sleep = false;
  def.group = kGroupVehicle;
  def.mask = kGroupStatic | kGroupDynamic;
  def.pose = {spawn.transformPoint(fromBt(com)), spawn.orientation};
  auto body = PhysicsWorld::Impl::makeBody(def, compound.get());
  // inertia of the whole vehicle outline, not of the compound's bounding box
  btVector3 inertia;
  const double length = s.contactLength() + 2 * (s.idler_offset + s.idler_radius);
  btBoxShape(btVector3(length / 2, (s.track_gauge + s.track_width) / 2, 0.6))
      .calculateLocalInertia(chassis_mass_, inertia);
  body->setMassProps(chassis_mass_, inertia);
  ShapeInfo info{ShapeKind::Compound, s.hull_size / 2, 0.0, {}};
  bodies_.push_back(physics_.impl().adopt(std::move(body), std::move(compound), std::move(children),
                                          std::move(info), BodyRole::Chassis, def.group, def.mask));
  // Bullet cannot give a compound's children their own friction: the guards get none
  physics_.setFrictionlessChildren(bodies_.front(), s.guard_frictionless ? guard_bits : 0);
}

void TrackedVehicle::addWheel(Side side, const Vec3& offset, double radius, const Pose& spawn) {
  BodyDef def;
  def.role = BodyRole::Wheel;
  def.mass = settings_.wheel_mass_kg;
  def.friction = settings_.track_friction;
  def.allow_sleep = false;
  def.group = kGroupVehicle;
  def.mask = kGroupStatic | kGroupDynamic;
  def.pose = {spawn.transformPoint(offset), spawn.orientation};
  const BodyId id = physics_.createSphere(def, radius);
  auto& impl = physics_.impl();
  btRigidBody* wheel = impl.rigidBody(id);
  // the wheel's local y stays the axle under the hinge, so the scaling stays lateral as it spins
  wheel->setAnisotropicFriction(btVector3(1, settings_.lateral_friction_scale, 1),
                                btCollisionObject::CF_ANISOTROPIC_FRICTION);
  btRigidBody* chassis = impl.rigidBody(bodies_.front());
  const btVector3 pivot = toBt(offset - settings_.comOffset());
  auto hinge = std::make_unique<btHingeConstraint>(*chassis, *wheel, pivot, btVector3(0, 0, 0),
                                                   lateralAxis(), lateralAxis());
  void* handle = impl.addConstraint(std::move(hinge), true);
  bodies_.push_back(id);
  wheels_.push_back(Wheel{id, side, radius, offset, handle});
}

std::vector<bool> TrackedVehicle::wheelsInContact() const {
  std::vector<bool> contact(wheels_.size(), false);
  const auto& impl = physics_.impl();
  const int manifolds = impl.dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = impl.dispatcher.getManifoldByIndexInternal(m);
    if (manifold->getNumContacts() == 0) continue;
    for (size_t w = 0; w < wheels_.size(); ++w) {
      const btRigidBody* body = impl.rigidBody(wheels_[w].body);
      if (manifold->getBody0() == body || manifold->getBody1() == body) contact[w] = true;
    }
  }
  return contact;
}

void TrackedVehicle::applyControls(const ControlFrame& control, double dt) {
  const TrackedVehicleSettings& s = settings_;
  const int gear = control.gear == Gear::Low ? 1 : 0;
  const double throttle = std::clamp<double>(control.throttle, -1, 1);
  const double steering = std::clamp<double>(control.steering, -1, 1);
  // steering right speeds the left track up and slows the right one; at zero throttle it pivots
  const double command[2] = {std::clamp(throttle + s.steering_gain * steering, -1.0, 1.0),
                             std::clamp(throttle - s.steering_gain * steering, -1.0, 1.0)};
  const double per_wheel_force =
      (control.handbrake ? s.brake_force : s.gear_max_force[gear]) / (2.0 * s.road_wheels_per_side);
  auto& impl = physics_.impl();
  btRigidBody* chassis = impl.rigidBody(bodies_.front());
  const btMatrix3x3& basis = chassis->getWorldTransform().getBasis();
  const btVector3 axle = basis * lateralAxis();

  for (const Wheel& wheel : wheels_) {
    auto* hinge = static_cast<btHingeConstraint*>(wheel.hinge);
    const double target_speed =
        control.handbrake ? 0.0 : command[int(wheel.side)] * s.gear_max_speed[gear];
    const double target_omega = target_speed / wheel.radius;
    const double max_torque = per_wheel_force * wheel.radius;
    // The handbrake locks each hinge at its current angle. A motor held at zero speed lets a
    // 40 kg wheel under a 5 t body creep (the solver does not converge on that mass ratio:
    // 2.5 cm/s on a 15 degree slope); a limit also corrects the position back, so it holds.
    if (control.handbrake && !last_control_.handbrake) {
      const double angle = hinge->getHingeAngle();
      hinge->setLimit(angle, angle);
    } else if (!control.handbrake && last_control_.handbrake) {
      hinge->setLimit(1, -1);  // lower above upper: free again
    }
    if (s.drive_mode == DriveMode::HingeMotor) {
      // Bullet's hinge motor drives A relative to B, so a forward spin of the wheel is negative
      hinge->enableAngularMotor(true, -target_omega, max_torque * dt);
    } else {
      // a DC-motor-like curve per wheel: full torque at stall, none at the target speed
      btRigidBody* body = impl.rigidBody(wheel.body);
      const double omega = (body->getAngularVelocity() - chassis->getAngularVelocity()).dot(axle);
      const double omega_max = s.gear_max_speed[gear] / wheel.radius;
      const double torque =
          max_torque * std::clamp((target_omega - omega) / (0.25 * omega_max), -1.0, 1.0);
      body->applyTorque(axle * torque);
      chassis->applyTorque(-axle * torque);
    }
  }

  // rolling resistance: a force on each track against its ground speed while it touches ground
  const std::vector<bool> contact = wheelsInContact();
  bool side_grounded[2] = {false, false};
  for (size_t w = 0; w < wheels_.size(); ++w) side_grounded[int(wheels_[w].side)] |= contact[w];
  const btVector3 forward = basis * btVector3(1, 0, 0);
  const double weight = s.mass_kg * 9.81;
  for (Side side : {Side::Left, Side::Right}) {
    if (!side_grounded[int(side)]) continue;
    const btVector3 arm =
        basis * toBt(Vec3(0, (side == Side::Left ? 0.5 : -0.5) * s.track_gauge, 0) - s.comOffset());
    const double ground_speed = chassis->getVelocityInLocalPoint(arm).dot(forward);
    // tanh makes it smooth through zero so it neither chatters nor pushes a vehicle at rest
    const double force = -0.5 * s.rolling_resistance * weight * std::tanh(ground_speed / 0.05);
    chassis->applyForce(forward * force, arm);
  }
  last_control_ = control;
}

void TrackedVehicle::resetTo(const Pose& pose) {
  physics_.teleport(chassis(), {pose.transformPoint(settings_.comOffset()), pose.orientation},
                    Vec3::Zero(), Vec3::Zero());
  for (const Wheel& wheel : wheels_)
    physics_.teleport(wheel.body, {pose.transformPoint(wheel.offset), pose.orientation},
                      Vec3::Zero(), Vec3::Zero());
}

Pose TrackedVehicle::chassisPose() const {
  Pose com = physics_.pose(chassis());
  com.position -= com.orientation * settings_.comOffset();
  return com;
}

Vec3 TrackedVehicle::velocity() const {
  return physics_.linearVelocity(chassis());
}

double TrackedVehicle::forwardSpeed() const {
  return velocity().dot(physics_.pose(chassis()).orientation * Vec3::UnitX());
}

double TrackedVehicle::yawRate() const {
  return physics_.angularVelocity(chassis()).z();
}

double TrackedVehicle::trackSpeed(Side side) const {
  const Quat orientation = physics_.pose(chassis()).orientation;
  const Vec3 axle = orientation * Vec3::UnitY();
  const Vec3 chassis_omega = physics_.angularVelocity(chassis());
  double sum = 0;
  int count = 0;
  for (const Wheel& wheel : wheels_) {
    if (wheel.side != side) continue;
    sum += (physics_.angularVelocity(wheel.body) - chassis_omega).dot(axle) * wheel.radius;
    ++count;
  }
  return count ? sum / count : 0.0;
}

Vec3 TrackedVehicle::carrySocket() const {
  return Vec3(-0.9, 0, settings_.hull_bottom + settings_.hull_size.z());
}

Vec3 TrackedVehicle::towAnchor() const {
  return Vec3(-settings_.hull_size.x() / 2 - 0.13, 0, 0.55);
}

Vec3 TrackedVehicle::frontWheelPosition() const {
  return physics_.pose(wheels_[1].body).position;
}

std::vector<Pose> TrackedVehicle::wheelPoses() const {
  std::vector<Pose> poses;
  for (const Wheel& wheel : wheels_) poses.push_back(physics_.pose(wheel.body));
  return poses;
}

void TrackedVehicle::fillSnapshot(VehicleSnapshot& out) const {
  out.chassis = chassisPose();
  out.wheels = wheelPoses();
  out.left_track_speed = trackSpeed(Side::Left);
  out.right_track_speed = trackSpeed(Side::Right);
  out.ground_speed = forwardSpeed();
  out.gear = last_control_.gear;
  out.handbrake = last_control_.handbrake;
  out.control = last_control_;
}

bool TrackedVehicle::owns(BodyId id) const {
  return std::find(bodies_.begin(), bodies_.end(), id) != bodies_.end();
}

GuardContactReport TrackedVehicle::guardContacts() const {
  GuardContactReport report;
  const auto& impl = physics_.impl();
  const btRigidBody* body = impl.rigidBody(chassis());
  const int guard_bits = guard_children_;
  for (int m = 0; m < impl.dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = impl.dispatcher.getManifoldByIndexInternal(m);
    const bool first = manifold->getBody0() == body;
    if (!first && manifold->getBody1() != body) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      const int child = first ? point.m_index0 : point.m_index1;
      if (child >= 0 && (guard_bits >> child & 1)) {
        ++report.guard_contacts;
        report.max_guard_friction =
            std::max<double>(report.max_guard_friction, point.m_combinedFriction);
      } else {
        ++report.other_contacts;
      }
    }
  }
  return report;
}

}  // namespace rcvsim
