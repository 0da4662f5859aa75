#include "rcvsim/sim/simulation.h"

#include <cmath>

#include "dust.h"
#include "interactions.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "rcvsim/world/world_builder.h"

namespace rcvsim {

struct Simulation::Impl {
  PhysicsWorld physics;
  WorldBodies world;
  std::vector<Event> events;
  Pose safe_pose;
  double last_safe_time = 0.0;
  ControlFrame previous_control;
  std::unique_ptr<Interactions> interactions;
  std::unique_ptr<DustEmitter> dust;
};

namespace {

// Trees and rocks stay clear of the spawn and the objective zones, and nothing grows through
// an obstacle, a prop or a rubble pile.
std::vector<KeepOut> vegetationKeepOuts(const SimulationDef& def) {
  std::vector<KeepOut> out;
  const Vec3& spawn = def.spawn.position;
  out.push_back({{spawn.x(), spawn.y(), 6.0}, false});
  for (const Objective& o : def.objectives)
    if (o.zone) out.push_back({{o.zone->x, o.zone->y, o.zone->radius + 1.0}, false});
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

Result<std::unique_ptr<Simulation>> Simulation::create(const SimulationDef& def) {
  Result<Heightfield> terrain = buildTerrain(def.world.terrain);
  if (!terrain) return terrain.errors();
  return std::make_unique<Simulation>(def, std::move(terrain).value());
}

Simulation::Simulation(const SimulationDef& def, Heightfield terrain)
    : def_(def), terrain_(std::move(terrain)), impl_(std::make_unique<Impl>()) {
  // the run's seed varies everything random in the world, the same seed repeats it exactly
  WorldDef world = def_.world;
  for (DebrisFieldDef& field : world.debris) field.seed ^= def_.seed * 0x9E3779B97F4A7C15ull;
  impl_->world = buildWorld(impl_->physics, world, terrain_);
  if (!def_.surfaces.empty())
    impl_->physics.setGroundFriction(impl_->world.terrain, [this](double x, double y) {
      const SurfaceLayer* layer = surfaceAt(def_.surfaces, x, y);
      return layer ? layer->friction : def_.world.terrain.friction;
    });
  plants_ = placeVegetation(terrain_, def_.surfaces, vegetationKeepOuts(def_),
                            def_.seed ^ 0x5EEDF1E1D5ull);
  addPlantBodies(impl_->physics, plants_);
  Pose spawn = def_.spawn;
  // the spawn's height is taken from the ground, with a centimetre to drop onto it
  spawn.position.z() = terrain_.heightAt(spawn.position.x(), spawn.position.y()) + 0.01;
  vehicle_ = std::make_unique<TrackedVehicle>(impl_->physics, def_.vehicle, spawn, def_.tools);
  impl_->dust = std::make_unique<DustEmitter>(def_, def_.seed);
  impl_->interactions = std::make_unique<Interactions>(impl_->physics, *vehicle_, def_, terrain_,
                                                       impl_->world.terrain, def_.seed);
  impl_->safe_pose = spawn;
}

Simulation::~Simulation() {
  // the props' and the vehicle's bodies live in the physics world, so they go first
  impl_->interactions.reset();
  vehicle_.reset();
}

double Simulation::time() const {
  return double(step_count_) / def_.step_hz;
}

PhysicsWorld& Simulation::physics() {
  return impl_->physics;
}

void Simulation::step(const ControlFrame& control) {
  const double dt = stepSeconds();
  const double now = time();
  auto emit = [&](EventKind kind, const Vec3& where, std::string detail) {
    impl_->events.push_back(Event{kind, now, where, std::move(detail)});
  };
  const Pose before = vehicle_->chassisPose();
  if (control.gear != impl_->previous_control.gear)
    emit(EventKind::GearChanged, before.position, control.gear == Gear::Low ? "low" : "normal");
  if (control.handbrake != impl_->previous_control.handbrake)
    emit(EventKind::HandbrakeChanged, before.position, control.handbrake ? "set" : "released");
  impl_->previous_control = control;

  impl_->interactions->beforeStep(control, now, impl_->events);
  vehicle_->applyControls(control, dt);
  impl_->physics.step(dt);
  ++step_count_;
  const size_t first_new_event = impl_->events.size();
  impl_->interactions->afterStep(time(), dt, impl_->events);
  impl_->dust->step(*vehicle_, impl_->physics, dt,
                    std::span<const Event>(impl_->events).subspan(first_new_event));

  // stability guard: a non-finite or absurd body must not poison the rest of the run
  const StabilityLimits& limits = def_.stability;
  bool reset_vehicle = false;
  for (BodyId id :
       impl_->physics.unstableBodies(limits.max_linear_speed, limits.max_angular_speed)) {
    if (vehicle_->owns(id)) {
      reset_vehicle = true;
    } else {
      emit(EventKind::BodyRemoved, before.position, "unstable body " + std::to_string(id.index));
      impl_->physics.destroyBody(id);
    }
  }
  if (reset_vehicle) {
    ++stability_resets_;
    Pose target = impl_->safe_pose;
    target.position.z() += 0.05;
    vehicle_->resetTo(target);
    emit(EventKind::StabilityReset, target.position,
         "vehicle reset to its pose at t=" + std::to_string(impl_->last_safe_time) + " s");
    return;
  }
  const Pose after = vehicle_->chassisPose();
  distance_m_ += (after.position - before.position).head<2>().norm();
  if (time() - impl_->last_safe_time >= limits.safe_pose_interval) {
    impl_->safe_pose = after;
    impl_->last_safe_time = time();
  }
}

RunState Simulation::runState() const {
  return impl_->interactions->runState();
}

const PropState* Simulation::prop(const std::string& name) const {
  return impl_->interactions->prop(name);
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

std::vector<Event> Simulation::takeEvents() {
  return std::exchange(impl_->events, {});
}

SimSnapshot Simulation::snapshot() {
  SimSnapshot snap;
  snap.time = time();
  snap.step = step_count_;
  vehicle_->fillSnapshot(snap.vehicle);
  impl_->physics.appendSnapshots(
      snap.bodies, {BodyRole::Obstacle, BodyRole::Debris, BodyRole::Prop, BodyRole::Fragment});
  impl_->interactions->fillSnapshot(snap);
  impl_->dust->fillSnapshot(snap);
  snap.events = takeEvents();
  return snap;
}

}  // namespace rcvsim
