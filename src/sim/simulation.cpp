#include "rcvsim/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>

#include "dust_emitter.h"
#include "interactions.h"
#include "radio_link.h"
#include "rcvsim/sim/build_cost.h"
#include "rcvsim/sim/objective_tracker.h"
#include "rcvsim/sim/world_bodies.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

struct Simulation::Impl {
  explicit Impl(const PhysicsSettings& settings) : physics(settings) {}
  PhysicsWorld physics;
  WorldBodies world;
  Pose safe_pose;
  double last_safe_time = 0.0;
  std::deque<double> reset_times;  ///< the stability resets of the storm window
  bool aborted = false;
  ControlFrame previous_control;
  std::unique_ptr<Interactions> interactions;
  std::unique_ptr<ObjectiveTracker> objectives;
  std::unique_ptr<DustEmitter> dust;
  std::unique_ptr<RadioLink> link;
  std::vector<InstructorCommand> commands;  ///< the instructor's, for the next step
  /// the vehicle faults in force and when each started (s); retired when over
  std::vector<std::pair<double, VehicleFault>> vehicle_faults;
};

namespace {

// Trees and rocks stay clear of the spawn and the objective zones, and nothing grows through
// an obstacle, a prop or a rubble pile.
std::vector<KeepOut> vegetationKeepOuts(const SimulationDef& def) {
  std::vector<KeepOut> out;
  const Vec3& spawn = def.spawn.position;
  out.push_back({{spawn.x(), spawn.y(), 6.0}, false});
  for (const Objective& o : def.objectives)
    if (o.zone) {
      // a circle around the zone: its own for a circle zone, else one through its farthest point
      const GroundPoint centre =
          o.zone->shape == Region::Shape::Circle ? o.zone->centre : o.zone->anchor();
      double reach = o.zone->radius;
      if (o.zone->shape != Region::Shape::Circle) {
        reach = 0;
        for (const GroundPoint& p : o.zone->outline()) reach = std::max(reach, (p - centre).norm());
      }
      out.push_back({{centre.x(), centre.y(), reach + 1.0}, false});
    }
  auto footprint = [&](const Pose& pose, const Vec3& size, double margin) {
    out.push_back(
        {{pose.position.x(), pose.position.y(), 0.5 * size.head<2>().norm() + margin}, true});
  };
  for (const ObstacleDef& o : def.world.obstacles) footprint(o.pose, o.size, 1.0);
  for (const PropDef& p : def.props) footprint(p.pose, p.size, 1.5);
  for (const DebrisFieldDef& d : def.world.debris)
    out.push_back({{d.centre.x(), d.centre.y(), d.radius + 1.0}, true});
  return out;
}

}  // namespace

namespace {

// the orientation of `heading` with its up along the plane fitted (least squares) through the
// ground under the road wheels, z = a + b u + c v in the heading's frame (u forward, v left)
Quat slopeUnder(const TrackedVehicleSettings& vehicle, const Heightfield& terrain,
                const Pose& heading) {
  Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
  Vec3 moments = Vec3::Zero();
  for (const WheelPlace& wheel : vehicle.wheelPlaces()) {
    if (wheel.idler) continue;  // raised off the ground: no part of the footprint
    const Vec3 at = heading.transformPoint(Vec3(wheel.centre.x(), wheel.centre.y(), 0));
    const Vec3 row(1, wheel.centre.x(), wheel.centre.y());
    normal_matrix += row * row.transpose();
    moments += row * terrain.heightAt(at.x(), at.y());
  }
  const Vec3 plane = normal_matrix.ldlt().solve(moments);
  const Vec3 up = heading.orientation * Vec3(-plane[1], -plane[2], 1).normalized();
  return Quat::FromTwoVectors(heading.orientation * Vec3::UnitZ(), up) * heading.orientation;
}

// how far a wheel's centre must rise (or may sink, when negative) for its sphere to clear the
// ground by kSpawnClearance: over points across its disc seen from above, the height at which a
// sphere of radius r + clearance above the ground at horizontal distance d no longer meets it
double liftToClear(const Heightfield& terrain, const Vec3& centre, double radius) {
  const double reach = radius + kSpawnClearance;
  double lift = -std::numeric_limits<double>::infinity();
  for (double share : {0.0, 0.25, 0.5, 0.75, 1.0})
    for (int k = 0; k < (share == 0 ? 1 : 8); ++k) {
      const double d = share * radius, angle = k * M_PI / 4;
      const double z =
          terrain.heightAt(centre.x() + d * std::cos(angle), centre.y() + d * std::sin(angle));
      lift = std::max(lift, z + std::sqrt(reach * reach - d * d) - centre.z());
    }
  return lift;
}

}  // namespace

// The heightfield's bilinear height stands in for the physics' triangles: the same on a plane, and
// on a twisted cell off by no more than a quarter of its twist (h00 + h11 - h01 - h10), by which a
// wheel may start in the ground and is pushed out, never further in. Static obstacles
// are not looked at: a scenario's spawn stands clear of them (checkPlacement), and a reset that
// would stand the vehicle on one is refused by clearPoseNear's overlap test rather than lifted
// onto it.
Pose poseOnGround(const TrackedVehicleSettings& vehicle, const Heightfield& terrain,
                  const Pose& pose) {
  const Pose heading{pose.position, yawRotation(pose.yaw())};
  Pose placed{pose.position, slopeUnder(vehicle, terrain, heading)};
  placed.position.z() = terrain.heightAt(pose.position.x(), pose.position.y());
  double lift = -std::numeric_limits<double>::infinity();
  for (const WheelPlace& wheel : vehicle.wheelPlaces())
    lift = std::max(lift, liftToClear(terrain, placed.transformPoint(wheel.centre), wheel.radius));
  placed.position.z() += lift;
  return placed;
}

std::vector<Error> validateSimulationDef(const SimulationDef& def) {
  std::vector<Error> errors;
  auto check = [&errors](bool ok, const char* field, const char* message) {
    if (!ok) errors.push_back(Error{"", 0, 0, field, message});
  };
  check(def.step_hz >= 30 && def.step_hz <= 2000, "step_hz", "must lie in [30, 2000] Hz");
  check(def.time_limit_s >= 0 && std::isfinite(def.time_limit_s), "time_limit_s",
        "must be finite and not negative");
  check(def.spawn.position.allFinite() && def.spawn.orientation.coeffs().allFinite(), "spawn",
        "must be finite");
  check(def.wind.allFinite(), "environment.wind_speed", "must be finite");
  if (const std::string problem = linkSettingsProblem(def.link); !problem.empty())
    errors.push_back(Error{"", 0, 0, "link", problem});
  for (size_t i = 0; i < def.faults.size(); ++i) {
    std::string problem = linkFaultProblem(def.faults[i]);
    const int camera = def.faults[i].camera;
    if (problem.empty() && def.faults[i].kind == LinkFaultKind::CameraFail &&
        camera >= int(def.vehicle.cameras.size()))
      problem = "camera must name one of the vehicle's cameras";
    if (!problem.empty())
      errors.push_back(Error{"", 0, 0, "faults[" + std::to_string(i) + "]", problem});
  }
  check(def.dust.density >= 0 && std::isfinite(def.dust.density), "dust.density",
        "must be finite and not negative");
  const StabilityLimits& s = def.stability;
  check(s.max_linear_speed > 0 && s.max_angular_speed > 0 && s.safe_pose_interval > 0 &&
            s.max_below_ground > 0 && s.storm_window > 0 && s.storm_resets >= 1 &&
            std::isfinite(s.max_linear_speed + s.max_angular_speed + s.safe_pose_interval +
                          s.max_below_ground + s.storm_window),
        "stability", "limits must be positive and finite");
  return errors;
}

Result<std::unique_ptr<Simulation>> Simulation::create(const SimulationDef& def,
                                                       const BuildProgress& progress) {
  if (progress) progress("terrain", 0.0);
  Result<Heightfield> terrain = buildTerrain(def.world.terrain);
  if (!terrain) return terrain.errors();
  return create(def, std::move(terrain).value(), progress);
}

Result<std::unique_ptr<Simulation>> Simulation::create(const SimulationDef& def,
                                                       Heightfield terrain,
                                                       const BuildProgress& progress) {
  if (std::vector<Error> errors = validateSimulationDef(def); !errors.empty()) return errors;
  const BuildCost cost = estimateBuildCost(def, terrain.width(), terrain.depth(), terrain.spacing);
  if (std::vector<Error> errors = buildCostErrors(cost); !errors.empty()) return errors;
  std::unique_ptr<Simulation> sim(new Simulation(def, std::move(terrain)));
  if (Status built = sim->build(progress, cost); !built) return built.errors();
  return sim;
}

Simulation::Simulation(const SimulationDef& def, Heightfield terrain)
    : def_(def),
      terrain_(std::move(terrain)),
      impl_(std::make_unique<Impl>(rigPhysicsSettings(def.vehicle))) {}

Status Simulation::build(const BuildProgress& progress, const BuildCost& cost) {
  // each stage starts at the estimated share of the work before it
  const auto stage = [&](const char* name, double seconds_before) {
    if (progress) progress(name, std::min(1.0, seconds_before / cost.seconds));
  };
  PhysicsWorld& physics = impl_->physics;
  stage("ground and obstacles", cost.terrain_seconds);
  // the run's seed varies everything random in the world, the same seed repeats it exactly
  WorldDef world = def_.world;
  for (DebrisFieldDef& field : world.debris) field.seed ^= def_.seed * 0x9E3779B97F4A7C15ull;
  impl_->world = buildWorld(physics, world, terrain_);
  if (!def_.surfaces.empty())
    physics.setGroundFriction(impl_->world.terrain, [this](double x, double y) {
      const SurfaceLayer* layer = surfaceAt(def_.surfaces, x, y);
      return layer ? layer->friction : def_.world.terrain.friction;
    });
  stage("plants", cost.terrain_seconds + cost.body_seconds);
  plants_ = placeVegetation(terrain_, def_.surfaces, vegetationKeepOuts(def_),
                            def_.seed ^ 0x5EEDF1E1D5ull);
  std::vector<BodyId> plant_bodies = addPlantBodies(physics, plants_);
  stage("the vehicle and props", cost.seconds - cost.body_seconds / 2);
  const Pose spawn = poseOnGround(def_.vehicle, terrain_, def_.spawn);
  Result<std::unique_ptr<TrackedVehicle>> vehicle =
      TrackedVehicle::create(physics, def_.vehicle, spawn, def_.tools);
  if (!vehicle) return vehicle.errors();
  vehicle_ = std::move(vehicle).value();
  impl_->dust = std::make_unique<DustEmitter>(def_, def_.seed);
  impl_->interactions = std::make_unique<Interactions>(
      physics, *vehicle_, def_, terrain_,
      WorldBodyIds{impl_->world.terrain, impl_->world.obstacles, std::move(plant_bodies)},
      def_.seed);
  impl_->objectives = std::make_unique<ObjectiveTracker>(def_);
  const Vec3& station = def_.link.station;
  const double station_ground = terrain_.contains(station.x(), station.y())
                                    ? terrain_.heightAt(station.x(), station.y())
                                    : 0.0;
  impl_->link = std::make_unique<RadioLink>(def_.link, def_.faults, def_.seed, station_ground);
  impl_->safe_pose = spawn;
  // every shape a body will ever use is registered now: fragments were cut at load
  model_.shapes = physics.shapes();
  model_.meshes = impl_->interactions->meshes();
  return Ok{};
}

Simulation::~Simulation() {
  // the props' and the vehicle's bodies live in the physics world, so they go first
  if (impl_) impl_->interactions.reset();
  vehicle_.reset();
}

double Simulation::time() const {
  return double(step_count_) / def_.step_hz;
}

const PhysicsWorld& Simulation::physics() const {
  return impl_->physics;
}

void Simulation::disturb(BodyId body, const Vec3& velocity) {
  impl_->physics.setLinearVelocity(body, velocity);
}

void Simulation::step(const ControlFrame& operator_control) {
  RCVSIM_ASSERT(impl_->physics.shapes().size() == model_.shapes.size(),
                "a shape was registered after the simulation was built");
  events_.clear();
  if (impl_->aborted) {  // nothing moves after an abort; the clock goes on, so loops end
    ++step_count_;
    return;
  }
  const double dt = stepSeconds();
  const double now = time();
  const Pose before = vehicle_->chassisPose();
  const bool failsafe_held = impl_->link->failsafeHolds();
  applyCommands(now);
  const ControlFrame control = acrossTheLink(operator_control, now);
  // the failsafe setting or letting go of its brake is its own doing, not the trainee's
  const EventSource source =
      failsafe_held != impl_->link->failsafeHolds() ? EventSource::Failsafe : EventSource::Trainee;
  if (control.gear != impl_->previous_control.gear)
    events_.emplace_back(now, before.position, source, GearChangedData{control.gear});
  if (control.handbrake != impl_->previous_control.handbrake)
    events_.emplace_back(now, before.position, source, HandbrakeChangedData{control.handbrake});
  impl_->previous_control = control;

  if (control.buttons & kButtonResetVehicle) resetToSafePose(now, EventSource::Trainee);
  impl_->interactions->beforeStep(control, now, events_);
  vehicle_->applyControls(control, dt);
  impl_->physics.step(dt);
  ++step_count_;
  const size_t first_new_event = events_.size();
  impl_->interactions->afterStep(time(), dt, events_);
  impl_->dust->step(*vehicle_, impl_->physics, dt,
                    std::span<const Event>(events_).subspan(first_new_event));
  const std::vector<Vec3> prop_positions = impl_->interactions->propPositions();
  impl_->objectives->update(objectiveInputs(dt, prop_positions), events_);
  if (guardStability(before)) return;
  const Pose after = vehicle_->chassisPose();
  distance_m_ += (after.position - before.position).head<2>().norm();
  if (time() - impl_->last_safe_time >= def_.stability.safe_pose_interval && onTheGround(after)) {
    impl_->safe_pose = after;
    impl_->last_safe_time = time();
  }
}

// what the vehicle gets of the operator's frame: the same on a perfect link; else delayed, lost
// or held by the failsafe. A reset is the simulator's, not a command to the vehicle: it never
// crosses the link, so one choice is one reset.
ControlFrame Simulation::acrossTheLink(const ControlFrame& sent, double now) {
  RadioLink& link = *impl_->link;
  if (!link.active()) return sent;
  // the signal changes slowly: 20 updates a second cost little and follow a driving vehicle
  const uint64_t every = std::max<uint64_t>(1, uint64_t(std::lround(def_.step_hz / 20.0)));
  if (step_count_ % every == 0) {
    const Pose chassis = vehicle_->chassisPose();
    const Vec3 antenna = chassis.position + chassis.orientation * Vec3(0, 0, kVehicleAntennaHeight);
    link.updateSignal(antenna, linkObstructionDb(link.station(), antenna, terrain_, impl_->physics),
                      now, events_);
  }
  ControlFrame to_vehicle = sent;
  to_vehicle.buttons &= ~uint32_t(kButtonResetVehicle);
  ControlFrame received = link.transmit(to_vehicle, step_count_, now, events_);
  received.buttons |= sent.buttons & kButtonResetVehicle;
  return received;
}

void Simulation::command(const InstructorCommand& command) {
  impl_->commands.push_back(command);
}

// the instructor's commands of this step, each with its event; then the drive the vehicle
// faults in force leave each track
void Simulation::applyCommands(double now) {
  const Vec3 at = vehicle_->chassisPose().position;
  const auto said = [&](auto data) {
    events_.emplace_back(now, at, EventSource::Instructor, data);
  };
  for (InstructorCommand& c : std::exchange(impl_->commands, {}))
    std::visit(Overloaded{
                   [&](const LinkCommand& l) {
                     impl_->link->command(l, EventSource::Instructor, now, events_);
                   },
                   [&](const VehicleFault& f) {
                     impl_->vehicle_faults.emplace_back(now, f);
                     said(VehicleFaultStartedData{f});
                   },
                   [&](const WeatherChange& w) { said(WeatherChangedData{w}); },
                   [&](InstructorOrder order) {
                     if (order == InstructorOrder::ResetVehicle)
                       resetToSafePose(now, EventSource::Instructor);
                     else
                       said(InstructorOrderData{order});
                   },
                   [&](InstructorText& t) {
                     if (t.note)
                       said(InstructorNoteData{{std::move(t.text)}});
                     else
                       said(InstructorMessageData{{std::move(t.text)}});
                   },
               },
               c);
  auto& faults = impl_->vehicle_faults;
  std::erase_if(faults, [&](const auto& f) {
    return f.second.duration_s > 0 && now >= f.first + f.second.duration_s;
  });
  std::array<double, 2> drive = {1.0, 1.0};
  for (const auto& [start, f] : faults) {
    if (f.kind == VehicleFaultKind::TrackDrive) drive[size_t(f.side)] = 0.0;
    if (f.kind == VehicleFaultKind::Power)
      for (double& share : drive) share *= f.fraction;
  }
  vehicle_->setDriveShare(drive);
}

// a non-finite or absurd body must not poison the rest of the run: other bodies are taken out,
// the vehicle is put back where it last stood safely; returns whether it was
bool Simulation::guardStability(const Pose& before) {
  const StabilityLimits& limits = def_.stability;
  PhysicsWorld& physics = impl_->physics;
  bool reset_vehicle = false;
  for (BodyId id : physics.unstableBodies(limits.max_linear_speed, limits.max_angular_speed)) {
    if (vehicle_->owns(id)) {
      reset_vehicle = true;
      continue;
    }
    events_.emplace_back(time(), before.position, EventSource::StabilityGuard,
                         BodyRemovedData{id, physics.role(id)});
    impl_->interactions->forget(id);
    physics.destroyBody(id);
  }
  // a vehicle that fell through the ground or off the terrain is as lost as a non-finite one
  if (!reset_vehicle && !onTheGround(vehicle_->chassisPose())) reset_vehicle = true;
  if (!reset_vehicle) return false;
  resetVehicle();
  return true;
}

bool Simulation::onTheGround(const Pose& chassis) const {
  const Vec3& p = chassis.position;
  return p.allFinite() && terrain_.contains(p.x(), p.y()) &&
         p.z() > terrain_.heightAt(p.x(), p.y()) - def_.stability.max_below_ground;
}

// the last safe pose, or the nearest place around it where the vehicle stands on the ground clear
// of every body; none when there is no such place within a few metres
std::optional<Pose> Simulation::clearPoseNear(const Pose& pose) const {
  const TrackedVehicleSettings& s = def_.vehicle;
  const double length = s.contactLength() + 2 * (s.idler_offset + s.idler_radius);
  const Vec3 half(length / 2, (s.track_gauge + s.track_width) / 2,
                  (s.hull_bottom + s.hull_size.z()) / 2);
  for (double ring : {0.0, 1.0, 2.0, 4.0}) {
    for (int k = 0; k < (ring == 0 ? 1 : 8); ++k) {
      Pose around = pose;
      around.position += ring * Vec3(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4), 0);
      if (!terrain_.contains(around.position.x(), around.position.y())) continue;
      const Pose candidate = poseOnGround(s, terrain_, around);
      // the box the vehicle fills, lifted clear of the ground it stands on
      Pose box = candidate;
      box.position = candidate.transformPoint(Vec3(0, 0, half.z() + 0.15));
      bool blocked = false;
      for (BodyId id : impl_->physics.overlapBox(box, half, kGroupStatic | kGroupDynamic))
        blocked |= id != impl_->world.terrain && !vehicle_->owns(id);
      if (!blocked) return candidate;
    }
  }
  return std::nullopt;
}

void Simulation::resetVehicle() {
  ++stability_resets_;
  const StabilityLimits& limits = def_.stability;
  std::deque<double>& resets = impl_->reset_times;
  resets.push_back(time());
  while (!resets.empty() && resets.front() < time() - limits.storm_window) resets.pop_front();
  const std::optional<Pose> target = clearPoseNear(impl_->safe_pose);
  // the vehicle is put back in any case, so what is left to draw and report stays finite
  if (target) vehicle_->resetTo(*target);
  if (int(resets.size()) >= limits.storm_resets || !target) {
    // resetting again and again helps nobody: the run ends, saying why
    impl_->aborted = true;
    events_.emplace_back(time(), impl_->safe_pose.position, EventSource::StabilityGuard,
                         RunFinishedData{RunState::Aborted});
    return;
  }
  events_.emplace_back(time(), target->position, EventSource::StabilityGuard,
                       StabilityResetData{impl_->last_safe_time});
}

RunState Simulation::runState() const {
  return impl_->aborted ? RunState::Aborted : impl_->objectives->runState();
}

ObjectiveInputs Simulation::objectiveInputs(double dt, const std::vector<Vec3>& positions) const {
  ObjectiveInputs in;
  in.time = time();
  in.dt = dt;
  in.chassis = vehicle_->chassisPose();
  in.ground_speed = vehicle_->velocity().head<2>().norm();
  in.forward_speed = vehicle_->forwardSpeed();
  in.throttle = impl_->previous_control.throttle;
  in.props = &impl_->interactions->props();
  in.prop_positions = &positions;
  in.obstacle_touched = &impl_->interactions->obstaclesTouched();
  in.carrying = impl_->interactions->carrying();
  in.towing = impl_->interactions->towing();
  in.resets = stability_resets_ + operator_resets_;
  return in;
}

// the operator's reset: back to the last safe pose, recorded in the run as an event
void Simulation::resetToSafePose(double now, EventSource source) {
  const std::optional<Pose> target = clearPoseNear(impl_->safe_pose);
  if (!target) return;
  vehicle_->resetTo(*target);
  events_.emplace_back(now, target->position, source, VehicleResetData{impl_->last_safe_time});
  operator_resets_ += source == EventSource::Trainee;
}

const PropState* Simulation::prop(const std::string& name) const {
  return impl_->interactions->prop(name);
}

HoldSnapshot Simulation::hold() const {
  return impl_->interactions->hold();
}

uint64_t Simulation::dustEmitted() const {
  return impl_->dust->emitted();
}

RopeState Simulation::rope() const {
  return impl_->interactions->rope();
}

uint64_t Simulation::stateHash() const {
  return impl_->physics.stateHash();
}

std::vector<ObjectiveSnapshot> Simulation::objectives() const {
  const std::vector<Vec3> prop_positions = impl_->interactions->propPositions();
  return impl_->objectives->snapshots(objectiveInputs(stepSeconds(), prop_positions));
}

SimSnapshot Simulation::snapshot() const {
  SimSnapshot snap;
  snap.time = time();
  snap.step = step_count_;
  vehicle_->fillSnapshot(snap.vehicle);
  impl_->physics.appendSnapshots(snap.bodies,
                                 {BodyRole::Obstacle, BodyRole::Debris, BodyRole::Fragment});
  impl_->interactions->fillSnapshot(snap);
  snap.objectives = objectives();
  snap.run_state = runState();
  snap.time_limit = def_.time_limit_s;
  impl_->dust->fillSnapshot(snap);
  snap.link = impl_->link->snapshot();
  return snap;
}

}  // namespace rcvsim
