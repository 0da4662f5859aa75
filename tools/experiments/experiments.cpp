#include "experiments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>

#include "rcvsim/core/tilt.h"
#include "rcvsim/physics/raycast_vehicle.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/objective_tracker.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/sim/world_bodies.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

namespace {

// flat ground 60 m x 20 m, the vehicle on the x axis, obstacles added by the caller
SimulationDef flatGround(const TrackedVehicleSettings& vehicle, double spawn_x) {
  SimulationDef def;
  def.vehicle = vehicle;
  def.world.terrain.procedural.amplitude = 0;
  def.spawn.position = Vec3(spawn_x, 0, 0);
  return def;
}

Heightfield flatField() {
  return makeFlatTerrain(121, 41, 0.5);
}

// the experiments' defs are built here from valid settings, so a failure is a bug of this file
std::unique_ptr<Simulation> build(const SimulationDef& def, Heightfield terrain) {
  Result<std::unique_ptr<Simulation>> sim = Simulation::create(def, std::move(terrain));
  RCVSIM_ASSERT(sim.ok(), "an experiment's simulation could not be built");
  return std::move(sim).value();
}

// Bullet's btRaycastVehicle as a near-rigid stand-in for the rig: the same mass, a ray at each
// road wheel and at each raised idler (as a cast-wheel tracked vehicle has, Jolt's for one), a
// very stiff suspension. The road wheels come first, left then right, then the idlers. Stiffness is
// per unit chassis mass in Bullet's units: with twelve wheels the static sag is g / (12 * 100) = 8
// mm, as near rigid as the ray-cast model stays stable at.
constexpr double kRaycastStiffness = 100.0;
constexpr double kRaycastRestLength = 0.10;

RaycastVehicleDef raycastReference(const TrackedVehicleSettings& s, const Pose& spawn) {
  RaycastVehicleDef def;
  def.chassis.role = BodyRole::Chassis;
  def.chassis.mass = s.mass_kg;
  def.chassis.allow_sleep = false;
  def.chassis.group = kGroupVehicle;
  def.chassis.mask = kGroupStatic | kGroupDynamic;
  def.chassis.pose = {spawn.transformPoint(s.comOffset()), spawn.orientation};
  // the rig's hull between the tracks is the body; the vehicle's whole outline its inertia
  const double length = s.contactLength() + 2 * (s.idler_offset + s.idler_radius);
  def.chassis.inertia_box = Vec3(length / 2, (s.track_gauge + s.track_width) / 2, 0.3);
  for (const Vec3& p : s.hullPoints()) def.chassis_outline.push_back(p - s.comOffset());
  def.rest_length = kRaycastRestLength;
  def.stiffness = kRaycastStiffness;
  def.damping = 4.0;
  def.compression = 4.0;
  def.max_travel_cm = 5.0;
  // Bullet's wheel friction is the whole contact's, along the wheel and across it alike: the
  // rig's track on the default ground (the rig's own friction across its tracks is lower)
  def.friction_slip = s.track_friction * TerrainDef{}.friction;
  def.max_suspension_force = 1e7;  // the default 6 kN cannot carry a 5.6 t body on 12 wheels
  def.roll_influence = 0.1;
  const double sag = 9.81 / (2 * s.road_wheels_per_side * kRaycastStiffness);
  const double first_x = 0.5 * s.contactLength();
  for (double side : {0.5, -0.5})
    for (int i = 0; i < s.road_wheels_per_side; ++i)
      def.wheels.push_back({Vec3(first_x - i * s.road_wheel_pitch, side * s.track_gauge,
                                 s.road_wheel_radius + kRaycastRestLength - sag) -
                                s.comOffset(),
                            s.road_wheel_radius, i == 0});
  // the idlers' rays reach the ground only where it rises under them, as the idlers do
  for (double side : {0.5, -0.5})
    for (double end : {1.0, -1.0})
      def.wheels.push_back({Vec3(end * (first_x + s.idler_offset), side * s.track_gauge,
                                 s.idler_lift + s.idler_radius + kRaycastRestLength - sag) -
                                s.comOffset(),
                            s.idler_radius, end > 0});
  return def;
}

ObstacleDef box(ObstacleKind kind, double x, Vec3 size) {
  ObstacleDef def;
  def.kind = kind;
  def.pose.position = Vec3(x, 0, 0);
  def.size = size;
  return def;
}

// runs until `done` or the timeout, with a fixed control frame
double runUntil(Simulation& sim, const ControlFrame& control, double timeout,
                const std::function<bool()>& done) {
  while (sim.time() < timeout && !done()) sim.step(control);
  return sim.time();
}

// the largest change of velocity over `steps` steps, per second
double peakAcceleration(const std::vector<Vec3>& velocity, size_t steps, double dt) {
  double peak = 0;
  for (size_t i = steps; i < velocity.size(); ++i)
    peak = std::max(peak, (velocity[i] - velocity[i - steps]).norm() / (double(steps) * dt));
  return peak;
}

// the front camera's place relative to the chassis' centre of mass, in the chassis' frame
Vec3 frontCameraArm(const TrackedVehicleSettings& v) {
  for (const CameraMount& c : v.cameras)
    if (c.name == "front") return c.position - v.comOffset();
  return v.cameras.empty() ? Vec3(-v.comOffset())
                           : Vec3(v.cameras.front().position - v.comOffset());
}

// a step's velocities of the chassis and of its front camera
void traceBody(WheelTrace& trace, const PhysicsWorld& physics, BodyId chassis, const Vec3& arm) {
  trace.body_v.push_back(physics.linearVelocity(chassis));
  trace.camera_v.push_back(physics.velocityAt(chassis, physics.toWorldDirection(chassis, arm)));
}

void fillAccelerations(WheelTrace& trace, double dt) {
  const size_t window = std::max<size_t>(1, size_t(std::lround(0.025 / dt)));
  trace.body_jolt = peakAcceleration(trace.body_v, 1, dt);
  trace.body_jolt_25ms = peakAcceleration(trace.body_v, window, dt);
  trace.camera_jolt = peakAcceleration(trace.camera_v, 1, dt);
  trace.camera_jolt_25ms = peakAcceleration(trace.camera_v, window, dt);
  for (size_t i = 1; i < trace.z.size(); ++i)
    trace.max_step_dz_mm =
        std::max(trace.max_step_dz_mm, 1000 * std::abs(trace.z[i] - trace.z[i - 1]));
  for (size_t i = 2; i < trace.z.size(); ++i) {
    const double wheel = (trace.z[i] - 2 * trace.z[i - 1] + trace.z[i - 2]) / (dt * dt);
    const double body =
        (trace.body_z[i] - 2 * trace.body_z[i - 1] + trace.body_z[i - 2]) / (dt * dt);
    trace.peak_wheel_accel = std::max(trace.peak_wheel_accel, std::abs(wheel));
    trace.peak_body_accel = std::max(trace.peak_body_accel, std::abs(body));
  }
}

// from the chassis origin to the front (or rear) of its idlers, along the track (m)
double idlerReach(const TrackedVehicleSettings& v) {
  return 0.5 * v.contactLength() + v.idler_offset + v.idler_radius;
}

double rearmostX(const TrackedVehicleSettings& v, const Pose& chassis) {
  return chassis.position.x() - idlerReach(v);
}

}  // namespace

StraightResult driveStraight(const TrackedVehicleSettings& vehicle, double distance,
                             double timeout) {
  SimulationDef def = flatGround(vehicle, -20);
  const std::unique_ptr<Simulation> made = build(def, flatField());
  Simulation& sim = *made;
  StraightResult result;
  ControlFrame control;
  control.throttle = 1;
  result.seconds = runUntil(sim, control, timeout, [&] {
    const Pose p = sim.vehicle().chassisPose();
    result.drift_m = std::max(result.drift_m, std::abs(p.position.y()));
    result.top_speed = std::max(result.top_speed, sim.vehicle().forwardSpeed());
    result.distance_m = p.position.x() + 20;
    return result.distance_m >= distance;
  });
  return result;
}

PivotResult pivotInPlace(const TrackedVehicleSettings& vehicle, double angle_deg, double timeout) {
  const std::unique_ptr<Simulation> made = build(flatGround(vehicle, 0), flatField());
  Simulation& sim = *made;
  PivotResult result;
  ControlFrame settle;
  runUntil(sim, settle, 0.5, [] { return false; });
  // a pivot turns about the centre of mass (0.15 m ahead of the middle), so that is the centre
  // that must stay put; the middle of the hull swings round it
  auto centre = [&sim] { return sim.physics().pose(sim.vehicle().chassis()).position; };
  const Vec3 start = centre();
  const double start_yaw = sim.vehicle().chassisPose().yaw();
  ControlFrame control;
  control.steering = 1;
  double turned = 0, previous_yaw = start_yaw;
  const double end = runUntil(sim, control, 0.5 + timeout, [&] {
    const Pose p = sim.vehicle().chassisPose();
    turned += wrapAngle(previous_yaw - p.yaw());  // right turns reduce the yaw
    previous_yaw = p.yaw();
    result.centre_shift_m = std::max(result.centre_shift_m, (centre() - start).head<2>().norm());
    result.peak_rate_deg_s =
        std::max(result.peak_rate_deg_s, -sim.vehicle().yawRate() * 180 / M_PI);
    return turned >= angle_deg * M_PI / 180;
  });
  result.turned = turned >= angle_deg * M_PI / 180;
  result.seconds = end - 0.5;
  return result;
}

TurnResult steadyTurn(const TrackedVehicleSettings& vehicle, double steering) {
  const std::unique_ptr<Simulation> made = build(flatGround(vehicle, -15), flatField());
  Simulation& sim = *made;
  ControlFrame control;
  control.throttle = 1;
  control.steering = float(steering);
  runUntil(sim, control, 4, [] { return false; });
  double yaw = 0, speed = 0;
  int samples = 0;
  runUntil(sim, control, 8, [&] {
    yaw += sim.vehicle().yawRate();
    speed += sim.vehicle().forwardSpeed();
    ++samples;
    return false;
  });
  TurnResult result;
  result.yaw_rate_deg_s = std::abs(yaw / samples) * 180 / M_PI;
  result.speed = speed / samples;
  result.radius_m = std::abs(result.speed / (yaw / samples));
  return result;
}

CrossingResult climbStep(const TrackedVehicleSettings& vehicle, double height, double timeout) {
  // the step's edge is at x = 0; the vehicle's front idler starts 1 m before it
  const double front = idlerReach(vehicle);
  SimulationDef def = flatGround(vehicle, -1.0 - front);
  def.world.obstacles.push_back(box(ObstacleKind::Step, 5.0, {10.0, 6.0, height}));
  const std::unique_ptr<Simulation> made = build(def, flatField());
  Simulation& sim = *made;
  CrossingResult result;
  ControlFrame control;
  control.throttle = 1;
  // in the low gear, as a driver takes a step: its torque at a crawl
  control.gear = Gear::Low;
  const double start = sim.vehicle().chassisPose().position.x();
  result.seconds = runUntil(sim, control, timeout, [&] {
    const Pose p = sim.vehicle().chassisPose();
    result.progress_m = p.position.x() - start;
    // across: the rear idler is past the edge and the chassis stands on the step
    return rearmostX(vehicle, p) > 0.2 && p.position.z() > height - 0.05;
  });
  result.crossed = result.seconds < timeout;
  return result;
}

CrossingResult crossBars(const TrackedVehicleSettings& vehicle, double height, double thickness,
                         double spacing, int count, double timeout) {
  const double front = idlerReach(vehicle);
  SimulationDef def = flatGround(vehicle, -front - 0.05);
  for (int i = 0; i < count; ++i)
    def.world.obstacles.push_back(
        box(ObstacleKind::Bar, thickness / 2 + i * spacing, {thickness, 6.0, height}));
  const std::unique_ptr<Simulation> made = build(def, flatField());
  Simulation& sim = *made;
  CrossingResult result;
  ControlFrame control;
  control.throttle = 1;
  const double start = sim.vehicle().chassisPose().position.x();
  const double last_bar = (count - 1) * spacing + thickness;
  result.seconds = runUntil(sim, control, timeout, [&] {
    const Pose p = sim.vehicle().chassisPose();
    result.progress_m = p.position.x() - start;
    return rearmostX(vehicle, p) > last_bar + 0.1;
  });
  result.crossed = result.seconds < timeout;
  return result;
}

SlopeHoldResult holdOnSlope(const TrackedVehicleSettings& vehicle, double slope_deg, bool handbrake,
                            double seconds) {
  SimulationDef def = flatGround(vehicle, 0);
  const double slope = slope_deg * M_PI / 180;
  // nose uphill: the slope rises along +x; pitch the spawn to lie on it
  def.spawn.orientation = Quat(Eigen::AngleAxisd(-slope, Vec3::UnitY()));
  const std::unique_ptr<Simulation> made = build(def, makeSlopeTerrain(121, 41, 0.5, slope_deg));
  Simulation& sim = *made;
  ControlFrame control;
  control.handbrake = handbrake;
  runUntil(sim, control, 1.0, [] { return false; });
  const Vec3 settled = sim.vehicle().chassisPose().position;
  runUntil(sim, control, 1.0 + seconds, [] { return false; });
  SlopeHoldResult result;
  result.slide_m = (sim.vehicle().chassisPose().position - settled).norm();
  result.seconds = seconds;
  return result;
}

InclineResult climbIncline(const TrackedVehicleSettings& vehicle, double slope_deg, double friction,
                           Gear gear, double rise, double timeout) {
  const double run = rise / std::tan(slope_deg * M_PI / 180);
  const double front = idlerReach(vehicle);
  // the ramp's foot at x = 0, its top at x = run, the plateau 12 m on from there
  SimulationDef def = flatGround(vehicle, -1.0 - front);
  ObstacleDef ramp = box(ObstacleKind::Ramp, run / 2, {run, 6.0, rise});
  ObstacleDef plateau = box(ObstacleKind::Step, run + 6.0, {12.0, 6.0, rise});
  ramp.friction = plateau.friction = friction;
  def.world.obstacles = {ramp, plateau};
  def.world.terrain.friction = friction;
  const std::unique_ptr<Simulation> made = build(def, makeFlatTerrain(161, 41, 0.5));
  Simulation& sim = *made;
  InclineResult result;
  ControlFrame control;
  control.throttle = 1;
  control.gear = gear;
  const double start = sim.vehicle().chassisPose().position.x();
  result.seconds = runUntil(sim, control, timeout, [&] {
    const Pose p = sim.vehicle().chassisPose();
    result.progress_m = p.position.x() - start;
    result.top_pitch_deg = std::max(result.top_pitch_deg, tiltOf(p, 90, 90).pitch_deg);
    result.reached_crest |= p.position.x() + front > run + 0.3;
    if (result.ramp_speed_mps == 0 && p.position.x() > 0.6 * run)
      result.ramp_speed_mps = sim.vehicle().forwardSpeed();
    return rearmostX(vehicle, p) > run + 0.3 && p.position.z() > rise - 0.1;
  });
  result.climbed = result.seconds < timeout;
  return result;
}

GapResult crossGap(const TrackedVehicleSettings& vehicle, double width, double timeout) {
  // a trench 1.5 m deep across the ground from x = 0 to x = width, on a 0.1 m grid
  Heightfield ground = makeFlatTerrain(401, 81, 0.1);
  const double depth = 1.5;
  for (int row = 0; row < ground.rows; ++row)
    for (int column = 0; column < ground.columns; ++column) {
      const double x = ground.minX() + column * ground.spacing;
      if (x > 1e-6 && x < width - 1e-6)
        ground.heights[size_t(row * ground.columns + column)] = -depth;
    }
  const double front = idlerReach(vehicle);
  const std::unique_ptr<Simulation> made = build(flatGround(vehicle, -0.5 - front), ground);
  Simulation& sim = *made;
  GapResult result;
  ControlFrame control;
  control.throttle = 1;
  result.seconds = runUntil(sim, control, timeout, [&] {
    const Pose p = sim.vehicle().chassisPose();
    result.fell_in |= p.position.z() < -0.4;
    return result.fell_in || (rearmostX(vehicle, p) > width + 0.2 && p.position.z() > -0.1);
  });
  result.crossed = !result.fell_in && result.seconds < timeout;
  return result;
}

SideSlopeResult standOnSideSlope(const TrackedVehicleSettings& vehicle, double slope_deg,
                                 double seconds) {
  // the slope rises along +x; the vehicle faces +y, so its left side is uphill
  SimulationDef def = flatGround(vehicle, 0);
  const double slope = slope_deg * M_PI / 180;
  def.spawn.orientation =
      Quat(Eigen::AngleAxisd(-slope, Vec3::UnitY()) * Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  const std::unique_ptr<Simulation> made = build(def, makeSlopeTerrain(121, 121, 0.5, slope_deg));
  Simulation& sim = *made;
  ControlFrame control;
  control.handbrake = true;
  runUntil(sim, control, 0.5, [] { return false; });
  const Vec3 settled = sim.vehicle().chassisPose().position;
  SideSlopeResult result;
  runUntil(sim, control, 0.5 + seconds, [&] {
    const double roll = tiltOf(sim.vehicle().chassisPose(), 90, 90).roll_deg;
    result.roll_deg = std::max(result.roll_deg, std::abs(roll));
    return result.roll_deg > 60;
  });
  result.tipped = result.roll_deg > 60;
  result.slide_m = (sim.vehicle().chassisPose().position - settled).head<2>().norm();
  return result;
}

SpeedResult accelerateAndStop(const TrackedVehicleSettings& vehicle, Gear gear) {
  const std::unique_ptr<Simulation> made = build(flatGround(vehicle, -25), flatField());
  Simulation& sim = *made;
  ControlFrame control;
  control.throttle = 1;
  control.gear = gear;
  std::vector<std::pair<double, double>> speeds;  // (time, forward speed)
  runUntil(sim, control, 8.0, [&] {
    speeds.emplace_back(sim.time(), sim.vehicle().forwardSpeed());
    return false;
  });
  SpeedResult result;
  result.top_speed = speeds.back().second;
  for (const auto& [t, v] : speeds)
    if (v >= 0.9 * result.top_speed) {
      result.time_to_90_s = t;
      break;
    }
  const double release_x = sim.vehicle().chassisPose().position.x();
  control.throttle = 0;
  const double end =
      runUntil(sim, control, 20.0, [&] { return std::abs(sim.vehicle().forwardSpeed()) < 0.01; });
  result.braking_s = end - 8.0;
  result.braking_m = sim.vehicle().chassisPose().position.x() - release_x;
  return result;
}

WheelTrace traceSphereRigOverStep(const TrackedVehicleSettings& vehicle, double speed,
                                  double height, double step_hz) {
  const double front = idlerReach(vehicle);
  SimulationDef def = flatGround(vehicle, -3.0 - front);
  def.step_hz = step_hz;
  def.world.obstacles.push_back(box(ObstacleKind::Step, 5.0, {10.0, 6.0, height}));
  TrackedVehicleSettings v = vehicle;
  // the experiment drives at about 1.5 m/s: a normal gear whose top speed is that, at full
  // throttle
  v.transmission.ratios[0] =
      v.engine.governed_rpm * M_PI / 30 * v.transmission.sprocket_radius / speed;
  def.vehicle = v;
  const std::unique_ptr<Simulation> made = build(def, flatField());
  Simulation& sim = *made;
  WheelTrace trace;
  ControlFrame control;
  control.throttle = 1;
  const double timeout = 12;
  while (sim.time() < timeout) {
    sim.step(control);
    const Vec3 wheel = sim.vehicle().frontWheelPosition();
    trace.time.push_back(sim.time());
    trace.x.push_back(wheel.x());
    trace.z.push_back(wheel.z());
    trace.body_z.push_back(sim.physics().pose(sim.vehicle().chassis()).position.z());
    traceBody(trace, sim.physics(), sim.vehicle().chassis(), frontCameraArm(v));
    if (rearmostX(v, sim.vehicle().chassisPose()) > 0.5) break;
  }
  trace.crossed = sim.time() < timeout;
  fillAccelerations(trace, 1.0 / step_hz);
  return trace;
}

WheelTrace traceRaycastOverStep(const TrackedVehicleSettings& vehicle, double speed, double height,
                                double step_hz) {
  PhysicsWorld physics;
  const Heightfield field = flatField();
  physics.createHeightfield(field, 0.8);
  addObstacle(physics, box(ObstacleKind::Step, 5.0, {10.0, 6.0, height}));
  Pose spawn;
  spawn.position = Vec3(-3.0 - 0.5 * vehicle.contactLength() - vehicle.idler_offset, 0, 0);
  RaycastVehicle car(physics, raycastReference(vehicle, spawn));
  WheelTrace trace;
  const double dt = 1.0 / step_hz;
  for (double t = 0; t < 12; t += dt) {
    // a stiff proportional speed controller within the normal gear's force
    const double force =
        std::clamp((speed - car.forwardSpeed()) * vehicle.mass_kg * 4.0,
                   -vehicle.gearPeakForce(Gear::Normal), vehicle.gearPeakForce(Gear::Normal));
    car.setEngineForce(force / car.wheelCount());
    physics.step(dt);
    const Vec3 wheel = car.wheelPosition(0);
    const Pose chassis = physics.pose(car.chassis());
    trace.time.push_back(t + dt);
    trace.x.push_back(wheel.x());
    trace.z.push_back(wheel.z());
    trace.body_z.push_back(chassis.position.z());
    traceBody(trace, physics, car.chassis(), frontCameraArm(vehicle));
    if (chassis.position.x() - 0.5 * vehicle.contactLength() > 0.5) {
      trace.crossed = true;
      break;
    }
  }
  fillAccelerations(trace, dt);
  return trace;
}

namespace {

// what the lane driver drives: the sphere rig in its simulation, or the ray-cast reference
class LaneVehicle {
 public:
  virtual ~LaneVehicle() = default;
  /// The chassis now.
  virtual Pose pose() const = 0;
  /// Speed along the chassis' forward axis (m/s).
  virtual double forwardSpeed() const = 0;
  /// One step under `control`, the objectives scored after it.
  virtual void step(const ControlFrame& control) = 0;
  /// Simulated time (s) and steps so far.
  virtual double time() const = 0;
  virtual uint64_t stepCount() const = 0;
  /// How the run stands, and the objective at `index`.
  virtual RunState runState() const = 0;
  virtual ObjectiveSnapshot objective(size_t index) const = 0;
};

class SphereRigOnLane : public LaneVehicle {
 public:
  explicit SphereRigOnLane(const SimulationDef& def) {
    auto sim = Simulation::create(def);
    RCVSIM_ASSERT(sim.ok(), "a lane's simulation could not be built");
    sim_ = std::move(sim).value();
  }
  Pose pose() const override { return sim_->vehicle().chassisPose(); }
  double forwardSpeed() const override { return sim_->vehicle().forwardSpeed(); }
  void step(const ControlFrame& control) override { sim_->step(control); }
  double time() const override { return sim_->time(); }
  uint64_t stepCount() const override { return sim_->stepCount(); }
  RunState runState() const override { return sim_->runState(); }
  ObjectiveSnapshot objective(size_t index) const override { return sim_->objectives()[index]; }
  /// The simulation it drives in.
  Simulation& simulation() { return *sim_; }

 private:
  std::unique_ptr<Simulation> sim_;
};

// The ray-cast reference on the lane's ground and obstacles, scored by the simulation's own
// objective tracker. Its tracks are the side's wheels, each side held to the speed the rig's
// tracks are driven (TrackedVehicleSettings::trackDrives: the engine's torque through the gear).
class RaycastOnLane : public LaneVehicle {
 public:
  explicit RaycastOnLane(const SimulationDef& def)
      : def_(def), physics_(rigPhysicsSettings(def.vehicle)), tracker_(def_) {
    Result<Heightfield> terrain = buildTerrain(def.world.terrain);
    RCVSIM_ASSERT(terrain.ok(), "a lane's terrain could not be built");
    terrain_ = std::move(terrain).value();
    buildWorld(physics_, def.world, terrain_);
    const RaycastVehicleDef car =
        raycastReference(def.vehicle, poseOnGround(def.vehicle, terrain_, def.spawn));
    for (const RaycastVehicleDef::Wheel& wheel : car.wheels)
      left_.push_back(wheel.connection.y() > 0);
    per_side_ = 0.5 * double(car.wheels.size());
    car_ = std::make_unique<RaycastVehicle>(physics_, car);
    touched_.assign(def.world.obstacles.size(), false);
    in_ = inputs(0);
  }
  Pose pose() const override { return physics_.pose(car_->chassis()); }
  double forwardSpeed() const override { return car_->forwardSpeed(); }
  void step(const ControlFrame& control) override {
    const TrackedVehicleSettings& s = def_.vehicle;
    const Vec3 forward = physics_.toWorldDirection(car_->chassis(), Vec3::UnitX());
    std::array<double, 2> speeds;
    for (int side = 0; side < 2; ++side) {
      const Vec3 track = physics_.toWorldDirection(
          car_->chassis(), Vec3(0, (side == 0 ? 0.5 : -0.5) * s.track_gauge, 0));
      speeds[size_t(side)] = physics_.velocityAt(car_->chassis(), track).dot(forward);
    }
    const std::array<TrackDrive, 2> drives = s.trackDrives(control, speeds);
    for (int side = 0; side < 2; ++side) {
      // the drive's whole force at 5 cm/s off its speed, as the rig's hinge motors give it
      const TrackDrive& drive = drives[size_t(side)];
      const double force =
          drive.max_force * std::clamp((drive.speed - speeds[size_t(side)]) / 0.05, -1.0, 1.0);
      for (int w = 0; w < car_->wheelCount(); ++w)
        if (left_[size_t(w)] == (side == 0)) car_->setWheelForce(w, force / per_side_);
    }
    const double dt = 1.0 / def_.step_hz;
    physics_.step(dt);
    ++steps_;
    in_ = inputs(dt);
    tracker_.update(in_, events_);
    events_.clear();
  }
  double time() const override { return double(steps_) / def_.step_hz; }
  uint64_t stepCount() const override { return steps_; }
  RunState runState() const override { return tracker_.runState(); }
  ObjectiveSnapshot objective(size_t index) const override {
    return tracker_.snapshots(in_)[index];
  }

 private:
  ObjectiveInputs inputs(double dt) const {
    ObjectiveInputs in;
    in.time = time();
    in.dt = dt;
    in.chassis = pose();
    in.ground_speed = physics_.linearVelocity(car_->chassis()).head<2>().norm();
    in.props = &props_;
    in.prop_positions = &prop_positions_;
    in.obstacle_touched = &touched_;
    return in;
  }

  const SimulationDef& def_;
  PhysicsWorld physics_;
  Heightfield terrain_;
  std::unique_ptr<RaycastVehicle> car_;
  std::vector<bool> left_;  ///< each wheel's side
  double per_side_ = 0;     ///< wheels a side: a track's force is shared evenly among them
  ObjectiveTracker tracker_;
  // a lane has no props, and nothing here tells the tracker what touched an obstacle
  std::vector<PropState> props_;
  std::vector<Vec3> prop_positions_;
  std::vector<bool> touched_;
  std::vector<Event> events_;
  ObjectiveInputs in_;
  uint64_t steps_ = 0;
};

// Steps `v` under `policy` until `finished` (asked every 0.1 s), the run ends, `seconds` pass or
// the vehicle has neither moved 0.3 m nor turned 10 degrees in 15 s; the chassis goes into `run`
// every 0.1 s.
void driveUntil(LaneVehicle& v, double step_hz, double seconds,
                const std::function<ControlFrame(const Pose&)>& policy,
                const std::function<bool()>& finished, LaneRun& run) {
  std::vector<std::pair<double, Pose>> recent;
  const int sample_every = std::max(1, int(std::lround(0.1 * step_hz)));
  while (v.time() < seconds && v.runState() == RunState::Running) {
    v.step(policy(v.pose()));
    if (v.stepCount() % uint64_t(sample_every) != 0) continue;
    const Pose pose = v.pose();
    const Tilt tilt = tiltOf(pose, 90, 90);
    run.time.push_back(v.time());
    run.x.push_back(pose.position.x());
    run.y.push_back(pose.position.y());
    run.z.push_back(pose.position.z());
    run.pitch_deg.push_back(tilt.pitch_deg);
    run.roll_deg.push_back(tilt.roll_deg);
    run.speed.push_back(v.forwardSpeed());
    if (finished()) break;
    recent.push_back({v.time(), pose});
    while (recent.front().first < v.time() - 15) recent.erase(recent.begin());
    const Pose& then = recent.front().second;
    if (v.time() > 15 && (then.position - pose.position).norm() < 0.3 &&
        std::abs(wrapAngle(then.yaw() - pose.yaw())) < 10 * M_PI / 180) {
      run.stalled = true;
      break;
    }
  }
  run.seconds = v.time();
  run.result = v.runState();
}

// the tow driver's turns and aim: full steering from 0.3 rad off
constexpr double kTowSteeringGain = 1 / 0.3;

}  // namespace

TrackedVehicleSettings fiveWheelVariant(const TrackedVehicleSettings& vehicle) {
  TrackedVehicleSettings five = vehicle;
  five.road_wheels_per_side = 5;
  five.road_wheel_pitch = vehicle.contactLength() / 4;
  return five;
}

TrackedVehicleSettings hingedVariant(const TrackedVehicleSettings& vehicle) {
  TrackedVehicleSettings hinged = vehicle;
  hinged.drive_mode = DriveMode::HingeMotor;
  return hinged;
}

LaneRun driveLane(const SimulationDef& def, int repetitions, double seconds, LaneRig rig) {
  const auto lane_objective =
      std::find_if(def.objectives.begin(), def.objectives.end(),
                   [](const Objective& o) { return o.kind == ObjectiveKind::RepeatLane; });
  RCVSIM_ASSERT(lane_objective != def.objectives.end(), "driveLane needs a repeat_lane");
  const Objective& lane = *lane_objective;
  const size_t index = size_t(lane_objective - def.objectives.begin());
  // out along the points and back along them; a loop goes round
  std::vector<Vec3> waypoints;
  for (size_t i = 1; i < lane.zone->points.size(); ++i)
    waypoints.push_back(Vec3(lane.zone->points[i].x(), lane.zone->points[i].y(), 0));
  if (lane.out_and_back)
    for (size_t i = lane.zone->points.size() - 1; i-- > 0;)
      waypoints.push_back(Vec3(lane.zone->points[i].x(), lane.zone->points[i].y(), 0));
  const Gear gear = lane.out_and_back ? Gear::Low : Gear::Normal;
  WaypointSettings drive;
  // close to each point before turning for the next, so the turns stay inside walled lanes
  drive.reach_m = 1.0;
  // square to the next point before it drives on: a walled lane leaves 45 cm a side
  drive.pivot_error_deg = 30;
  drive.align_deg = 5;
  WaypointDriver driver(waypoints, drive);
  std::unique_ptr<LaneVehicle> vehicle;
  if (rig == LaneRig::Raycast)
    vehicle = std::make_unique<RaycastOnLane>(def);
  else
    vehicle = std::make_unique<SphereRigOnLane>(def);
  LaneVehicle& v = *vehicle;
  const int asked = std::min(repetitions, lane.repetitions);
  LaneRun run;
  driveUntil(
      v, def.step_hz, seconds,
      [&](const Pose& chassis) {
        ControlFrame control = driver.drive(chassis);
        control.gear = gear;
        return control;
      },
      [&] { return v.objective(index).repetitions >= asked; }, run);
  const ObjectiveSnapshot snap = v.objective(index);
  run.repetitions = snap.repetitions;
  run.faults = snap.repetition_faults;
  run.mean_repetition_s = snap.repetition_time_s;
  return run;
}

LaneRun driveTowLane(const SimulationDef& def, double seconds) {
  const auto tow =
      std::find_if(def.objectives.begin(), def.objectives.end(),
                   [](const Objective& o) { return o.kind == ObjectiveKind::TowIntoZone; });
  RCVSIM_ASSERT(tow != def.objectives.end(), "driveTowLane needs a tow_into_zone");
  const size_t index = size_t(tow - def.objectives.begin());
  SphereRigOnLane rig(def);
  Simulation& sim = rig.simulation();
  const Vec3 zone(tow->zone->anchor().x(), tow->zone->anchor().y(), 0);
  // turn to face the zone, back up to the sled until the rope reaches it, tie it, pull
  enum class Phase { Turn, Reverse, Pull } phase = Phase::Turn;
  std::optional<WaypointDriver> driver;
  LaneRun run;
  driveUntil(
      rig, def.step_hz, seconds,
      [&](const Pose& chassis) {
        ControlFrame control;
        const Vec3 at(chassis.position.x(), chassis.position.y(), 0);
        // the sled's body, not the objectives' standing: that builds every objective's view;
        // a sled broken or lost ends the drive (the run then stalls)
        const PropState* towed = sim.prop(tow->target);
        if (!towed || towed->broken || towed->lost) return control;
        const Vec3 sled = sim.physics().pose(towed->body).position.cwiseProduct(Vec3(1, 1, 0));
        const double to_zone = std::atan2(zone.y() - at.y(), zone.x() - at.x());
        if (phase == Phase::Turn) {
          control.steering = steeringTowards(chassis.yaw(), to_zone, kTowSteeringGain);
          if (std::abs(wrapAngle(to_zone - chassis.yaw())) < 3 * M_PI / 180) phase = Phase::Reverse;
        } else if (phase == Phase::Reverse) {
          // the rear, where the tow eye is, aims at the sled
          control.throttle = -0.5f;
          control.steering =
              steeringTowards(chassis.yaw() + M_PI,
                              std::atan2(sled.y() - at.y(), sled.x() - at.x()), kTowSteeringGain);
          if (sim.hold().tow_in_reach.valid()) {
            control = ControlFrame{};
            control.buttons = kButtonTow;
            // past the zone's anchor by the sled's distance behind, so the sled ends inside
            WaypointSettings pull;
            pull.reach_m = 1.0;
            driver.emplace(
                std::vector<Vec3>{zone + (zone - sled).normalized() * (at - sled).norm()}, pull);
            phase = Phase::Pull;
          }
        } else {
          control = driver->drive(chassis);
        }
        control.gear = Gear::Low;
        return control;
      },
      [&] { return sim.objectives()[index].done(); }, run);
  run.repetitions = sim.objectives()[index].done() ? 1 : 0;
  if (run.repetitions) run.mean_repetition_s = sim.objectives()[index].settled_time;
  return run;
}

SledResult towSled(const TrackedVehicleSettings& vehicle, double mass_kg) {
  SimulationDef def = flatGround(vehicle, 0);
  PropDef sled;
  sled.name = "sled";
  sled.kind = PropKind::Crate;
  sled.pose.position = Vec3(-4.0, 0, 0);
  sled.size = {2.0, 1.2, 0.4};
  sled.mass_kg = mass_kg;
  sled.towable = Towable{Vec3(1.0, 0, 0.0)};  // its front edge, towards the tow eye
  def.props.push_back(sled);
  std::unique_ptr<Simulation> sim = build(def, flatField());
  Simulation& s = *sim;
  ScriptedAutopilot script({ScriptCommand{0.5, {}, {}, {}, {}, kButtonTow},
                            ScriptCommand{1.0, 1.0f, 0.0f, Gear::Low, {}, 0}});
  const double start = s.physics().pose(s.prop("sled")->body).position.x();
  double pull_sum = 0, at_16 = start;
  int pull_samples = 0;
  while (s.time() < 21) {
    s.step(script.next(s.time()));
    if (s.time() < 16) {
      if (const PropState* p = s.prop("sled"); p && !p->broken && !p->lost)
        at_16 = s.physics().pose(p->body).position.x();
      continue;
    }
    pull_sum += s.rope().tension;
    ++pull_samples;
  }
  SledResult r;
  const PropState* towed = s.prop("sled");
  if (!towed || towed->broken || towed->lost) return r;
  r.moved_m = s.physics().pose(towed->body).position.x() - start;
  const double last_5s = s.physics().pose(towed->body).position.x() - at_16;
  r.pulled = towed->towed && last_5s >= 0.5 * vehicle.gearTopSpeed(Gear::Low) * 5;
  r.speed_mps = last_5s / 5;
  r.pull_n = pull_samples ? pull_sum / pull_samples : 0;
  return r;
}

}  // namespace rcvsim
