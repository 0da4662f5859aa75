#include "interactions.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rcvsim/core/random.h"
#include "rcvsim/scenario/scenario.h"

namespace rcvsim {

namespace {

// pieces a material breaks into, and its density for the pieces of a fixed (massless) prop
struct MaterialInfo {
  int pieces;
  double density;
};

MaterialInfo materialInfo(Material m) {
  switch (m) {
    case Material::Glass:
      return {30, 2500};
    case Material::Wood:
      return {16, 600};
    case Material::Brick:
      return {20, 1900};
    case Material::Concrete:
      return {24, 2400};
  }
  return {16, 1000};
}

// Whether two boxes overlap: no separating axis among their faces' normals and the cross
// products of their edges (the fifteen axes of the separating-axis test for boxes).
bool boxesOverlap(const Pose& a, const Vec3& half_a, const Pose& b, const Vec3& half_b) {
  const Eigen::Matrix3d axes_a = a.orientation.toRotationMatrix();
  const Eigen::Matrix3d axes_b = b.orientation.toRotationMatrix();
  const Vec3 apart = b.position - a.position;
  auto separates = [&](const Vec3& axis) {
    if (axis.squaredNorm() < 1e-12) return false;  // parallel edges: a face normal decides
    double reach = 0;
    for (int i = 0; i < 3; ++i)
      reach += half_a[i] * std::abs(axes_a.col(i).dot(axis)) +
               half_b[i] * std::abs(axes_b.col(i).dot(axis));
    return std::abs(apart.dot(axis)) > reach;
  };
  for (int i = 0; i < 3; ++i) {
    if (separates(axes_a.col(i)) || separates(axes_b.col(i))) return false;
    for (int j = 0; j < 3; ++j)
      if (separates(axes_a.col(i).cross(axes_b.col(j)))) return false;
  }
  return true;
}

template <typename Id>
Id indexOf(const std::vector<BodyId>& bodies, BodyId body) {
  const auto it = std::find(bodies.begin(), bodies.end(), body);
  return it == bodies.end() ? Id{} : Id{uint32_t(it - bodies.begin())};
}

}  // namespace

Interactions::Interactions(PhysicsWorld& physics, TrackedVehicle& vehicle, const SimulationDef& def,
                           const Heightfield& terrain, WorldBodyIds world, uint64_t seed,
                           InteractionSettings settings)
    : physics_(physics),
      vehicle_(vehicle),
      terrain_(terrain),
      world_(std::move(world)),
      settings_(settings),
      seed_(seed) {
  props_.reserve(def.props.size());
  for (const PropDef& p : def.props) {
    PropState state;
    state.id = PropId{uint32_t(props_.size())};
    state.def = &p;
    BodyDef body;
    body.role = BodyRole::Prop;
    body.mass = p.mass_kg;
    body.group = p.mass_kg > 0 ? kGroupDynamic : kGroupStatic;
    body.mask = kGroupAll;
    body.pose = p.pose;
    const Vec3 at = p.pose.position;
    body.pose.position.z() = terrain.heightAt(at.x(), at.y()) + at.z() + p.size.z() / 2;
    state.body = physics.createBox(body, p.size / 2);
    if (!p.mesh.empty()) {
      const auto known = std::find(meshes_.begin(), meshes_.end(), p.mesh);
      state.mesh = MeshId{uint32_t(known - meshes_.begin())};
      if (known == meshes_.end()) meshes_.push_back(p.mesh);
    }
    if (p.breakable) {
      // cut once at load, and the pieces' shapes registered, so a break only spawns bodies
      FractureSettings cut;
      cut.pieces = materialInfo(p.breakable->material).pieces;
      cut.seed = seed ^ std::hash<std::string>{}(p.name);
      state.cells = fractureBox(p.size / 2, cut);
      for (const Fragment& cell : state.cells)
        state.cell_shapes.push_back(physics.addShape(hullShape(cell.points)));
    }
    props_.push_back(std::move(state));
  }
  obstacle_touched_.assign(world_.obstacles.size(), false);
}

const PropState* Interactions::prop(const std::string& name) const {
  for (const PropState& p : props_)
    if (p.def->name == name) return &p;
  return nullptr;
}

PropState* Interactions::propOfBody(BodyId id) {
  return const_cast<PropState*>(std::as_const(*this).propOfBody(id));
}

const PropState* Interactions::propOfBody(BodyId id) const {
  for (const PropState& p : props_)
    if (!p.broken && !p.lost && p.body == id) return &p;
  return nullptr;
}

// the towable prop nearest the tow eye within the rope's length: the few towable props are
// measured, the world is not queried (a box query around the vehicle tested every ground triangle
// under it, twice a frame: 5 ms of a --no-render frame)
const PropState* Interactions::towCandidate() const {
  const Vec3 eye = vehicle_.chassisPose().transformPoint(vehicle_.towAnchor());
  const PropState* best = nullptr;
  double best_distance = settings_.rope_length;
  for (const PropState& p : props_) {
    if (!p.def->towable || p.broken || p.lost || p.carried) continue;
    const double d = (physics_.pose(p.body).transformPoint(p.def->towable->anchor) - eye).norm();
    if (d <= best_distance) best = &p, best_distance = d;
  }
  return best;
}

// the carryable prop nearest the vehicle whose box reaches into its footprint grown by the reach
const PropState* Interactions::carryCandidate() const {
  const Pose chassis = vehicle_.chassisPose();
  const PropState* best = nullptr;
  double best_distance = 1e9;
  for (const PropState& p : props_) {
    if (!p.def->carryable || p.broken || p.lost || p.towed) continue;
    const Pose pose = physics_.pose(p.body);
    if (!inReach(pose, p.def->size / 2)) continue;
    const double d = (pose.position - chassis.position).norm();
    if (d < best_distance) best = &p, best_distance = d;
  }
  return best;
}

// tow and carry are pressed by the trainee: what they do, or why not, is the trainee's
Event Interactions::refused(double time, Hold hold, Refusal why) const {
  return Event(time, vehicle_.chassisPose().position, EventSource::Trainee,
               ActionRefusedData{hold, why});
}

std::vector<Vec3> Interactions::propPositions() const {
  std::vector<Vec3> out;
  for (const PropState& p : props_)
    out.push_back(p.body.valid() ? physics_.pose(p.body).position : p.def->pose.position);
  return out;
}

RopeState Interactions::rope() const {
  return physics_.ropeState(rope_);
}

// whether a box at `pose` reaches into the reach volume: the vehicle's footprint grown by the
// reach on every side, from 1 m below its contact line to 3 m above
bool Interactions::inReach(const Pose& pose, const Vec3& half_extents) const {
  const TrackedVehicleSettings& s = vehicle_.settings();
  const double length = s.contactLength() + 2 * (s.idler_offset + s.idler_radius);
  const Vec3 half(length / 2 + settings_.reach,
                  (s.track_gauge + s.track_width) / 2 + settings_.reach, 2.0);
  Pose volume = vehicle_.chassisPose();
  volume.position += volume.orientation * Vec3(0, 0, 1.0);
  return boxesOverlap(volume, half, pose, half_extents);
}

void Interactions::beforeStep(const ControlFrame& control, double time,
                              std::vector<Event>& events) {
  if (control.buttons & kButtonTow) toggleTow(events, time);
  if (control.buttons & kButtonCarry) toggleCarry(events, time);
}

void Interactions::toggleTow(std::vector<Event>& events, double time) {
  const Pose chassis = vehicle_.chassisPose();
  const Vec3 eye = chassis.transformPoint(vehicle_.towAnchor());
  if (towed_) {
    physics_.destroyRope(rope_);
    rope_ = {};
    towed_->towed = false;
    events.emplace_back(time, eye, EventSource::Trainee, ReleaseData{{towed_->id, Hold::TowRope}});
    towed_ = nullptr;
    return;
  }
  PropState* best = const_cast<PropState*>(towCandidate());
  if (!best) {
    events.push_back(refused(time, Hold::TowRope, Refusal::NothingInReach));
    return;
  }
  // anchors in the bodies' own frames (centres of mass) for the constraint
  const Pose com = physics_.pose(vehicle_.chassis());
  const Vec3 eye_local = com.orientation.inverse() * (eye - com.position);
  rope_ = physics_.createRope(vehicle_.chassis(), eye_local, best->body, best->def->towable->anchor,
                              settings_.rope_length);
  best->towed = true;
  towed_ = best;
  rope_was_taut_ = false;
  events.emplace_back(time, eye, EventSource::Trainee, AttachData{{best->id, Hold::TowRope}});
}

void Interactions::toggleCarry(std::vector<Event>& events, double time) {
  if (carried_) {
    // no free ground on the right: it stays on the deck, and the operator is told
    if (!setDown(events, time))
      events.push_back(refused(time, Hold::Deck, Refusal::NoRoomToSetDown));
    return;
  }
  PropState* best = const_cast<PropState*>(carryCandidate());
  if (!best) {
    events.push_back(refused(time, Hold::Deck, Refusal::NothingInReach));
    return;
  }
  // the paper found the attachment unstable with physics on: the load becomes kinematic and
  // collides with nothing while it rides on the deck
  physics_.setCarried(best->body, true);
  best->carried = best->was_carried = true;
  carried_ = best;
  events.emplace_back(time, physics_.pose(best->body).position, EventSource::Trainee,
                      AttachData{{best->id, Hold::Deck}});
}

// sets the load down to the vehicle's right, on the first patch of free ground
bool Interactions::setDown(std::vector<Event>& events, double time) {
  const Pose chassis = vehicle_.chassisPose();
  const TrackedVehicleSettings& s = vehicle_.settings();
  const Vec3 half = carried_->def->size / 2;
  const double side = (s.track_gauge + s.track_width) / 2 + half.y() + 0.3;
  for (double extra : {0.0, 0.5, 1.0, 1.5, 2.5}) {
    Pose target;
    target.orientation = chassis.orientation;
    target.position = chassis.transformPoint(Vec3(0, -(side + extra), 0));
    target.position.z() =
        terrain_.heightAt(target.position.x(), target.position.y()) + half.z() + 0.02;
    bool blocked = false;
    for (BodyId id : physics_.overlapBox(target, half * 0.95, kGroupAll))
      blocked |= id != carried_->body && id != world_.terrain;
    if (blocked) continue;
    physics_.setCarried(carried_->body, false);
    physics_.teleport(carried_->body, target, vehicle_.velocity(), Vec3::Zero());
    carried_->carried = false;
    events.emplace_back(time, target.position, EventSource::Trainee,
                        ReleaseData{{carried_->id, Hold::Deck}});
    carried_ = nullptr;
    return true;
  }
  return false;
}

void Interactions::shatter(PropState& prop, const Vec3& where, double energy, VehiclePart part,
                           double time, std::vector<Event>& events) {
  const Pose pose = physics_.pose(prop.body);
  const Vec3 velocity = physics_.linearVelocity(prop.body);
  const Material material = prop.def->breakable->material;
  const double box_volume = prop.def->size.prod();
  const double density =
      prop.def->mass_kg > 0 ? prop.def->mass_kg / box_volume : materialInfo(material).density;
  physics_.destroyBody(prop.body);
  prop.body = {};
  prop.broken = true;
  SplitMix64 lifetime_rng(seed_ ^ std::hash<std::string>{}(prop.def->name) ^ 0x5bd1e995);
  for (size_t i = 0; i < prop.cells.size(); ++i) {
    const Fragment& cell = prop.cells[i];
    BodyDef def;
    def.role = BodyRole::Fragment;
    def.mass = density * cell.volume;
    def.pose = {pose.transformPoint(cell.centroid), pose.orientation};
    def.linear_velocity = velocity;
    def.friction = 0.6;
    def.rolling_friction = 0.02;
    def.spinning_friction = 0.02;
    const BodyId id = physics_.createBody(def, prop.cell_shapes[i]);
    const double death =
        time + lifetime_rng.uniform(settings_.fragment_life_min, settings_.fragment_life_max);
    prop.fragments.emplace_back(id, death);
  }
  // a prop the vehicle broke is the trainee's doing; one that broke in a fall is nobody's
  const EventSource source = part == VehiclePart::None ? EventSource::System : EventSource::Trainee;
  events.emplace_back(time, where, source, BreakData{prop.id, material, part, energy});
}

Event Interactions::impactEvent(const ContactImpulse& c, bool vehicle_is_a, VehiclePart part,
                                double time) const {
  const BodyId other = vehicle_is_a ? c.b : c.a;
  ImpactData hit;
  hit.part = part;
  hit.hit = physics_.exists(other) ? physics_.role(other) : BodyRole::Debris;
  hit.obstacle = indexOf<ObstacleId>(world_.obstacles, other);
  hit.plant = indexOf<PlantId>(world_.plants, other);
  for (const PropState& p : props_)
    if (!p.broken && p.body == other) hit.prop = p.id;
  hit.impulse = c.impulse;
  return Event(time, c.point, EventSource::Trainee, hit);
}

// this step's contacts: impacts on the vehicle, touched props, impulses towards breaking
void Interactions::sumImpulses(double time, double dt, std::vector<Event>& events) {
  step_impulse_.assign(props_.size(), 0.0);
  world_impulse_.assign(props_.size(), 0.0);
  step_point_.assign(props_.size(), Vec3::Zero());
  step_part_.assign(props_.size(), VehiclePart::None);
  for (const ContactImpulse& c : physics_.contactImpulses(1.0)) {
    const bool vehicle_a = vehicle_.owns(c.a), vehicle_b = vehicle_.owns(c.b);
    if (!vehicle_a && !vehicle_b) {
      // a loose breakable prop also breaks on what it hits: a fall, a collision
      for (BodyId side : {c.a, c.b}) {
        PropState* p = propOfBody(side);
        if (!p || !p->def->breakable || p->def->mass_kg <= 0) continue;
        world_impulse_[p->id.index] += c.impulse;
        step_point_[p->id.index] = c.point;
      }
      continue;
    }
    const BodyId other = vehicle_a ? c.b : c.a;
    const VehiclePart part =
        vehicle_.partAt(vehicle_a ? c.a : c.b, vehicle_a ? c.child_a : c.child_b);
    // the tracks running on the ground are the rumble, not knocks: without suspension even
    // the 1 cm settle at the spawn puts 40 kN through a road wheel for a step
    const bool rolling = other == world_.terrain && part == VehiclePart::Wheel;
    if (!rolling && c.impulse / dt > settings_.impact_force &&
        time - last_impact_time_ > settings_.impact_gap) {
      last_impact_time_ = time;
      events.push_back(impactEvent(c, vehicle_a, part, time));
    }
    const ObstacleId obstacle = indexOf<ObstacleId>(world_.obstacles, other);
    if (obstacle.valid()) obstacle_touched_[obstacle.index] = true;
    PropState* p = propOfBody(other);
    if (!p) continue;
    p->hit = true;
    if (!p->def->breakable) continue;
    // a hit through the spike puts the load on a point; the hull spreads it over its front
    const bool through_spike = part == VehiclePart::Spike;
    step_impulse_[p->id.index] += c.impulse * (through_spike ? 1.0 : settings_.blunt_share);
    step_point_[p->id.index] = c.point;
    step_part_[p->id.index] = part;
  }
}

void Interactions::breakProps(double time, double dt, std::vector<Event>& events) {
  const size_t window = std::max<size_t>(1, size_t(std::lround(settings_.break_window / dt)));
  for (size_t i = 0; i < props_.size(); ++i) {
    PropState& p = props_[i];
    if (p.broken || p.lost || !p.def->breakable) continue;
    p.impulses.emplace_back(step_impulse_[i], world_impulse_[i]);
    if (p.impulses.size() > window) p.impulses.pop_front();
    double from_vehicle = 0, from_world = 0;
    for (const auto& [v, w] : p.impulses) from_vehicle += v, from_world += w;
    // the energy the summed impulses take out of the vehicle and out of the prop itself: J^2/2m
    double energy = from_vehicle * from_vehicle / (2 * vehicle_.settings().mass_kg);
    if (p.def->mass_kg > 0) energy += from_world * from_world / (2 * p.def->mass_kg);
    if (energy >= p.def->breakable->threshold_j)
      shatter(p, step_point_[i], energy, step_part_[i], time, events);
  }
}

// fragments live a random while, so a scene full of them keeps its speed
void Interactions::expireFragments(double time, std::vector<Event>& events) {
  for (PropState& p : props_) {
    if (p.fragments.empty()) continue;
    auto expired = [&](const std::pair<BodyId, double>& f) {
      if (f.second > time) return false;
      physics_.destroyBody(f.first);
      return true;
    };
    p.fragments.erase(std::remove_if(p.fragments.begin(), p.fragments.end(), expired),
                      p.fragments.end());
    if (p.fragments.empty())
      events.emplace_back(time, Vec3::Zero(), EventSource::System, FragmentsExpiredData{p.id});
  }
}

void Interactions::carryAndTow(double time, std::vector<Event>& events) {
  if (carried_) {
    const Vec3 lift(0, 0, carried_->def->size.z() / 2 + 0.01);
    Pose on_deck = vehicle_.chassisPose();
    on_deck.position = on_deck.transformPoint(vehicle_.carrySocket() + lift);
    physics_.teleport(carried_->body, on_deck, Vec3::Zero(), Vec3::Zero());
  }
  if (towed_) {
    const RopeState r = physics_.ropeState(rope_);
    const bool taut = r.distance >= r.length - 0.02;
    if (taut && !rope_was_taut_)
      events.emplace_back(time, r.anchor_b, EventSource::Trainee, RopeTautData{towed_->id});
    rope_was_taut_ = taut;
  }
}

void Interactions::afterStep(double time, double dt, std::vector<Event>& events) {
  sumImpulses(time, dt, events);
  breakProps(time, dt, events);
  expireFragments(time, events);
  carryAndTow(time, events);
}

void Interactions::forget(BodyId body) {
  for (PropState& p : props_) {
    std::erase_if(p.fragments, [body](const auto& f) { return f.first == body; });
    if (p.body != body) continue;
    // an unstable prop is gone: whatever held it lets go
    if (towed_ == &p) {
      physics_.destroyRope(rope_);
      rope_ = {};
      towed_ = nullptr;
    }
    if (carried_ == &p) carried_ = nullptr;
    p.body = {};
    p.lost = true;
    p.towed = p.carried = false;
  }
}

HoldSnapshot Interactions::hold() const {
  HoldSnapshot hold;
  if (const PropState* p = towed_ ? nullptr : towCandidate()) hold.tow_in_reach = p->id;
  if (const PropState* p = carried_ ? nullptr : carryCandidate()) hold.carry_in_reach = p->id;
  if (towed_) hold.towed = towed_->id;
  if (carried_) hold.carried = carried_->id;
  return hold;
}

void Interactions::fillSnapshot(SimSnapshot& out) const {
  if (towed_) {
    const RopeState r = physics_.ropeState(rope_);
    out.ropes.push_back({r.anchor_a, r.anchor_b, r.length, r.tension});
  }
  out.hold = hold();
  // props are drawn with their models
  for (const PropState& p : props_) {
    if (p.broken || p.lost) continue;
    BodySnapshot body = physics_.snapshotOf(p.body);
    body.mesh = p.mesh;
    out.bodies.push_back(body);
  }
}

}  // namespace rcvsim
