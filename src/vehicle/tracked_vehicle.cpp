// The rig follows the paper's section III. Choices below were measured with `rcvsim-bench rig`
// (pivot rate, straight-line drift, step and bar crossing, step time); see that tool's table.
//
// - Drive (DriveMode::Belt, the default): the wheel spheres and the guards (the tracks' lower
//   runs) are children of the chassis' compound and a belt per track runs over them
//   (PhysicsWorld::createBelt): each contact's friction drives the chassis along the belt towards
//   the speed the governor holds, with up to the pull the engine's torque gives the track
//   (TrackedVehicleSettings::trackDrives), shared among its contacts by their grip, as a track's
//   belt pushes where it is loaded. One rigid body carries the vehicle, so the solver has its
//   contacts' rows and no joints. The contacts give as the track's rubber does
//   (track_stiffness): rigid, the chassis took 151 m/s^2 in one step over a 10 cm step.
// - DriveMode::HingeMotor, the paper's rig, kept for comparison: each wheel its own body on a
//   hinge whose motor takes a share of the track's torque, and frictionless cuboid guards. Its
//   16 hinges are two thirds of the solver's rows, and at a 125:1 chassis-to-wheel mass ratio
//   five Gauss-Seidel iterations leave a drift: it slid 0.36 m across a 10 degree slope with the
//   handbrake on, where the belts stand on 15 degrees (their friction across holds 16), and crept
//   downhill without it (rcvsim-bench proving-ground, --compare; docs/physics.md's tables).
// - Figures (rcvsim-bench rig, defaults): 10 m straight drifts under 1 mm; a 90 degree pivot
//   takes 1.6 s at up to 69 deg/s with the centre of mass moving 10 cm; half steering at full
//   throttle turns at 17 deg/s; the 20 cm step takes 3.5 s, the bar field 5.0 s; 18 us a step
//   against the hinged rig's 45 us (same run).
// - Solver: 5 iterations behave as 10 and 20 do in every manoeuvre above, for 18 us a step
//   against 22 and 30 us.
// - Friction: full along the track, a fraction across it (the belt's lateral share; the hinged
//   wheels' anisotropic friction), with two friction directions in the solver. With isotropic
//   friction a 90 degree pivot takes 2.5 s instead of 1.6: the sideways scrubbing of the long
//   track dominates.
// - Rolling resistance: a force per track against its ground speed, proportional to the weight
//   (Bullet's rolling friction on spheres is not a physical model of a track).
#include "rcvsim/vehicle/tracked_vehicle.h"

#include <algorithm>
#include <cmath>

namespace rcvsim {

namespace {

// the tanh width of the rolling resistance: smooth through zero, so it neither chatters nor
// pushes a vehicle at rest (m/s)
constexpr double kRollingSmoothing = 0.05;
// The share of a track's drive force its wheels split evenly; the rest goes to each wheel by the
// load it carried in the last step (its contacts' push along the chassis' up). A track's belt
// carries the sprocket's pull to where the vehicle's weight presses it onto the ground, so the
// wheels on a crest that carry the whole vehicle push with most of the track's force; the even
// part keeps the unloaded wheels turning with the belt.
constexpr double kEvenDriveShare = 0.25;
// and no wheel more than three even shares: a piece of rubble wedged under one wheel can take
// more than the vehicle's weight, and the whole track's force on a 40 kg wheel throws it about
constexpr double kMostDriveShares = 3.0;

double vehicleLength(const TrackedVehicleSettings& s) {
  return s.contactLength() + 2 * (s.idler_offset + s.idler_radius);
}

}  // namespace

PhysicsSettings rigPhysicsSettings(const TrackedVehicleSettings& settings) {
  PhysicsSettings physics;
  physics.solver_iterations = settings.solver_iterations;
  // two friction directions let the anisotropic scaling act across the track as well as along
  // it; a randomised (seeded, so still deterministic) constraint order removes the sideways
  // creep a fixed Gauss-Seidel order gives a pivot turn (measured: 0.18 m -> 0.01 m per 90 deg)
  physics.two_friction_directions = true;
  physics.randomize_constraint_order = true;
  return physics;
}

Result<std::unique_ptr<TrackedVehicle>> TrackedVehicle::create(
    PhysicsWorld& physics, const TrackedVehicleSettings& settings, const Pose& spawn,
    const FittedTools& tools) {
  std::vector<Error> errors = settings.validate();
  const PhysicsSettings need = rigPhysicsSettings(settings), have = physics.settings();
  if (have.solver_iterations != need.solver_iterations || !have.two_friction_directions ||
      !have.randomize_constraint_order)
    errors.push_back(Error{"", 0, 0, "physics",
                           "the world must be created with rigPhysicsSettings() of these vehicle "
                           "settings (solver iterations, friction directions, constraint order)"});
  if (!spawn.position.allFinite() || !spawn.orientation.coeffs().allFinite())
    errors.push_back(Error{"", 0, 0, "spawn", "the spawn pose is not finite"});
  if (!errors.empty()) return errors;
  std::unique_ptr<TrackedVehicle> vehicle(new TrackedVehicle(physics, settings));
  const TrackedVehicleSettings& s = settings;
  for (const WheelPlace& place : s.wheelPlaces())
    vehicle->wheels_.push_back(Wheel{BodyId{}, place.left ? Side::Left : Side::Right, place.radius,
                                     place.centre, JointId{}, -1});
  vehicle->buildChassis(spawn, tools);
  if (s.drive_mode == DriveMode::Belt) {
    for (Side side : {Side::Left, Side::Right}) {
      BeltDef belt;
      belt.body = vehicle->chassis();
      for (const Wheel& wheel : vehicle->wheels_)
        if (wheel.side == side) belt.child_mask |= 1u << wheel.child;
      if (s.guard) belt.child_mask |= 1u << vehicle->guard_child_[int(side)];
      belt.lateral_friction_scale = s.lateral_friction_scale;
      belt.contact_stiffness = s.track_stiffness;
      belt.contact_damping = s.track_damping;
      vehicle->belts_[int(side)] = physics.createBelt(belt);
    }
  } else {
    for (Wheel& wheel : vehicle->wheels_) vehicle->addWheelBody(wheel, spawn);
  }
  return vehicle;
}

TrackedVehicle::TrackedVehicle(PhysicsWorld& physics, const TrackedVehicleSettings& settings)
    : physics_(physics), settings_(settings) {}

TrackedVehicle::~TrackedVehicle() {
  for (auto it = bodies_.rbegin(); it != bodies_.rend(); ++it) physics_.destroyBody(*it);
}

ShapeInfo TrackedVehicle::chassisShape(const FittedTools& tools) {
  const TrackedVehicleSettings& s = settings_;
  const Vec3 com = s.comOffset();
  ShapeInfo compound = compoundShape(s.hull_size / 2);
  auto add = [&](ShapeInfo child, const Vec3& offset) {
    Pose pose;
    pose.position = offset;
    compound.children.push_back({physics_.addShape(std::move(child)), pose});
    return int(compound.children.size() - 1);
  };
  // the hull: a box whose underside rises from the end road wheels to its nose and tail
  ShapeInfo hull = hullShape({}, kThinHullMargin);
  for (const Vec3& p : s.hullPoints()) hull.hull_points.push_back(p - com);
  add(std::move(hull), Vec3::Zero());

  if (s.guard) {
    // One guard per track. With belts it is the track's lower run: flat just above the contact
    // line between the road wheels, rising along the track line to the raised idlers, and a
    // part of its track's belt, so that where it carries the vehicle (over a crest, on a bar) it
    // pulls with its share of the track's drive, as the track's own lower run would. With hinged
    // wheels it is the paper's frictionless cuboid between the end road wheels.
    const double first_x = 0.5 * s.contactLength(), idler_x = first_x + s.idler_offset;
    const double c = s.guard->clearance, lift = s.idler_lift + c, top = lift + s.guard->height;
    const double half_width = 0.45 * s.track_width;
    const std::vector<std::array<double, 2>> profile =
        s.drive_mode == DriveMode::Belt
            ? std::vector<std::array<double, 2>>{{-idler_x, lift}, {-first_x, c},  {first_x, c},
                                                 {idler_x, lift},  {idler_x, top}, {-idler_x, top}}
            : std::vector<std::array<double, 2>>{{-first_x, c},
                                                 {first_x, c},
                                                 {first_x, c + s.guard->height},
                                                 {-first_x, c + s.guard->height}};
    for (double side : {0.5, -0.5}) {
      ShapeInfo guard = hullShape({}, kThinHullMargin);
      for (const auto& p : profile)
        for (double dy : {-half_width, half_width})
          guard.hull_points.push_back(Vec3(p[0], side * s.track_gauge + dy, p[1]) - com);
      const int child = add(std::move(guard), Vec3::Zero());
      guard_children_ |= 1u << child;
      guard_child_[side > 0 ? 0 : 1] = child;
    }
  }
  if (s.drive_mode == DriveMode::Belt) {
    for (Wheel& wheel : wheels_) {
      wheel.child = add(sphereShape(wheel.radius), wheel.offset - com);
      wheel_children_ |= 1u << wheel.child;
    }
  }
  const double hull_top = s.hull_bottom + s.hull_size.z();
  if (tools.spike) {
    // a pointed ram ahead of the hull at bumper height, as in the model: a contact through it
    // concentrates the load on a small area (see the simulation's break rule)
    ShapeInfo spike = hullShape({}, kThinHullMargin);
    const double front = s.hull_size.x() / 2, z = 0.60, r = 0.10;
    for (double dy : {-r, r})
      for (double dz : {-r, r}) spike.hull_points.push_back(Vec3(front, dy, z + dz) - com);
    spike.hull_points.push_back(Vec3(front + 0.9, 0, z) - com);
    spike_child_ = add(std::move(spike), Vec3::Zero());
  }
  if (tools.shield) {
    // an armour plate standing across the deck in front of the carried load
    shield_child_ =
        add(boxShape(Vec3(0.03, s.hull_size.y() / 2, 0.30)), Vec3(-0.25, 0, hull_top + 0.30) - com);
  }
  return compound;
}

void TrackedVehicle::buildChassis(const Pose& spawn, const FittedTools& tools) {
  const TrackedVehicleSettings& s = settings_;
  // with hinged wheels the chassis is the vehicle less its wheels; with belts it is all of it
  chassis_mass_ =
      s.mass_kg - (s.drive_mode == DriveMode::Belt ? 0.0 : wheels_.size() * s.wheel_mass_kg);
  BodyDef def;
  def.role = BodyRole::Chassis;
  def.mass = chassis_mass_;
  def.friction = s.track_friction;
  def.allow_sleep = false;
  def.group = kGroupVehicle;
  def.mask = kGroupStatic | kGroupDynamic;
  def.pose = {spawn.transformPoint(s.comOffset()), spawn.orientation};
  // inertia of the whole vehicle outline, not of the compound's bounding box
  def.inertia_box = Vec3(vehicleLength(s) / 2, (s.track_gauge + s.track_width) / 2, 0.6);
  bodies_.push_back(physics_.createBody(def, physics_.addShape(chassisShape(tools))));
  // Bullet cannot give a compound's children their own friction: the physics sets it per
  // contact. A belt's lower run has the track's friction, within the belt's drive.
  if (s.guard && s.drive_mode == DriveMode::HingeMotor)
    physics_.setChildFriction(chassis(), guard_children_, s.guard->friction);
}

void TrackedVehicle::addWheelBody(Wheel& wheel, const Pose& spawn) {
  BodyDef def;
  def.role = BodyRole::Wheel;
  def.mass = settings_.wheel_mass_kg;
  def.friction = settings_.track_friction;
  // the wheel's local y stays the axle under the hinge, so the scaling stays lateral as it spins
  def.anisotropic_friction = Vec3(1, settings_.lateral_friction_scale, 1);
  def.allow_sleep = false;
  def.group = kGroupVehicle;
  def.mask = kGroupStatic | kGroupDynamic;
  def.pose = {spawn.transformPoint(wheel.offset), spawn.orientation};
  wheel.body = physics_.createSphere(def, wheel.radius);
  HingeDef hinge;
  hinge.a = chassis();
  hinge.b = wheel.body;
  hinge.pivot_a = wheel.offset - settings_.comOffset();
  bodies_.push_back(wheel.body);
  wheel.hinge = physics_.createHinge(hinge);
}

void TrackedVehicle::applyControls(const ControlFrame& control, double dt) {
  const TrackedVehicleSettings& s = settings_;
  const std::array<double, 2> ground_speeds = {groundSpeed(Side::Left), groundSpeed(Side::Right)};
  const std::array<TrackDrive, 2> drives = s.trackDrives(control, ground_speeds);
  for (int side : {0, 1}) {
    track_target_[side] = drives[side].speed;
    // a track that lost its drive rolls free; the brakes keep their force
    track_force_[side] =
        drives[side].max_force * (control.handbrake ? 1.0 : drive_share_[size_t(side)]);
  }
  std::array<bool, 2> grounded = {false, false};
  if (s.drive_mode == DriveMode::Belt) {
    for (int side : {0, 1}) {
      physics_.driveBelt(belts_[side], track_target_[side], track_force_[side]);
      grounded[side] = physics_.beltLoad(belts_[side]) > 0;
      belt_travel_[side] += track_target_[side] * dt;
    }
  } else {
    std::vector<BodyId> wheel_bodies;
    for (const Wheel& wheel : wheels_) wheel_bodies.push_back(wheel.body);
    // a wheel's load: the part of its contacts' push that holds the vehicle up off the ground
    const Vec3 up = physics_.toWorldDirection(chassis(), Vec3::UnitZ());
    std::vector<double> loads;
    for (const Vec3& push : physics_.normalImpulses(wheel_bodies))
      loads.push_back(push.isZero() ? 0.0 : std::max(push.dot(up), 1e-9));
    driveWheels(control, dt, loads);
    for (size_t w = 0; w < wheels_.size(); ++w) grounded[int(wheels_[w].side)] |= loads[w] > 0;
  }
  applyRollingResistance(grounded, ground_speeds);
  last_control_ = control;
}

// from the centre of mass to the middle of a track's ground line, in the world's axes
Vec3 TrackedVehicle::trackArm(Side side) const {
  return physics_.toWorldDirection(
      chassis(), Vec3(0, (side == Side::Left ? 0.5 : -0.5) * settings_.track_gauge, 0) -
                     settings_.comOffset());
}

// the chassis' speed over the ground along its forward axis where a track runs (m/s)
double TrackedVehicle::groundSpeed(Side side) const {
  const Vec3 forward = physics_.toWorldDirection(chassis(), Vec3::UnitX());
  return physics_.velocityAt(chassis(), trackArm(side)).dot(forward);
}

void TrackedVehicle::driveWheels(const ControlFrame& control, double dt,
                                 const std::vector<double>& loads) {
  double side_load[2] = {0, 0};
  for (size_t w = 0; w < wheels_.size(); ++w) side_load[int(wheels_[w].side)] += loads[w];
  const double wheels_per_side = 0.5 * double(wheels_.size());
  for (size_t w = 0; w < wheels_.size(); ++w) {
    const Wheel& wheel = wheels_[w];
    const double target_omega = track_target_[int(wheel.side)] / wheel.radius;
    const double load = side_load[int(wheel.side)];
    const double share =
        load > 0
            ? std::min(kEvenDriveShare / wheels_per_side + (1 - kEvenDriveShare) * loads[w] / load,
                       kMostDriveShares / wheels_per_side)
            : 1 / wheels_per_side;
    const double max_torque = share * track_force_[int(wheel.side)] * wheel.radius;
    // The handbrake locks each hinge at its current angle. A motor held at zero speed lets a
    // 40 kg wheel under a 5 t body creep (the solver does not converge on that mass ratio:
    // 2.5 cm/s on a 15 degree slope); a limit also corrects the position back, so it holds.
    if (control.handbrake && !last_control_.handbrake) {
      const double angle = physics_.hingeAngle(wheel.hinge);
      physics_.setHingeLimits(wheel.hinge, angle, angle);
    } else if (!control.handbrake && last_control_.handbrake) {
      physics_.setHingeLimits(wheel.hinge, 1, -1);  // lower above upper: free again
    }
    // the hinge motor drives b relative to a, so a forward spin of the wheel is negative
    physics_.setHingeMotor(wheel.hinge, -target_omega, max_torque * dt);
  }
}

// a force on each track against its ground speed while it touches ground
void TrackedVehicle::applyRollingResistance(const std::array<bool, 2>& side_grounded,
                                            const std::array<double, 2>& ground_speeds) {
  const TrackedVehicleSettings& s = settings_;
  const Vec3 forward = physics_.toWorldDirection(chassis(), Vec3::UnitX());
  const double weight = s.mass_kg * physics_.settings().gravity.norm();
  for (Side side : {Side::Left, Side::Right}) {
    if (!side_grounded[int(side)]) continue;
    const double force = -0.5 * s.rolling_resistance * weight *
                         std::tanh(ground_speeds[int(side)] / kRollingSmoothing);
    physics_.applyForce(chassis(), forward * force, trackArm(side));
  }
}

void TrackedVehicle::resetTo(const Pose& pose) {
  physics_.teleport(chassis(), {pose.transformPoint(settings_.comOffset()), pose.orientation},
                    Vec3::Zero(), Vec3::Zero());
  for (const Wheel& wheel : wheels_)
    if (wheel.body.valid())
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
  // a belt runs at its commanded speed: where the ground does not follow, the belt slips on it
  if (settings_.drive_mode == DriveMode::Belt) return track_target_[int(side)];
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

Pose TrackedVehicle::wheelPose(const Wheel& wheel, const Pose& chassis) const {
  if (wheel.body.valid()) return physics_.pose(wheel.body);
  // a wheel in the chassis turns with its belt's travel
  const double angle = belt_travel_[int(wheel.side)] / wheel.radius;
  return {chassis.transformPoint(wheel.offset),
          chassis.orientation * Quat(Eigen::AngleAxisd(angle, Vec3::UnitY()))};
}

Vec3 TrackedVehicle::carrySocket() const {
  return Vec3(-0.9, 0, settings_.hull_bottom + settings_.hull_size.z());
}

Vec3 TrackedVehicle::towAnchor() const {
  return Vec3(-settings_.hull_size.x() / 2 - 0.13, 0, 0.55);
}

Vec3 TrackedVehicle::frontWheelPosition() const {
  return wheelPose(wheels_[1], chassisPose()).position;
}

std::vector<Pose> TrackedVehicle::wheelPoses() const {
  std::vector<Pose> poses;
  const Pose chassis = chassisPose();
  for (const Wheel& wheel : wheels_) poses.push_back(wheelPose(wheel, chassis));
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

VehiclePart TrackedVehicle::partAt(BodyId body, int child) const {
  if (body == chassis()) {
    if (child == spike_child_ && spike_child_ >= 0) return VehiclePart::Spike;
    if (child == shield_child_ && shield_child_ >= 0) return VehiclePart::Shield;
    if (child >= 0 && child < 32 && (guard_children_ >> child & 1)) return VehiclePart::Guard;
    if (child >= 0 && child < 32 && (wheel_children_ >> child & 1)) return VehiclePart::Wheel;
    return VehiclePart::Hull;
  }
  return owns(body) ? VehiclePart::Wheel : VehiclePart::None;
}

}  // namespace rcvsim
