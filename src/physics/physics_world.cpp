#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include <algorithm>
#include <cmath>

#include "bullet_world.h"
#include "rcvsim/core/hash.h"
#include "rope_constraint.h"

namespace rcvsim {

namespace {

bool finite(const btVector3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool finite(const btTransform& t) {
  const btMatrix3x3& b = t.getBasis();
  return finite(t.getOrigin()) && finite(b[0]) && finite(b[1]) && finite(b[2]);
}

// Small pieces need a small collision margin or they float visibly above the ground.
double hullMargin(const std::vector<Vec3>& points) {
  Eigen::AlignedBox3d box;
  for (const Vec3& p : points) box.extend(p);
  return std::clamp(0.1 * box.sizes().minCoeff(), 0.002, 0.04);
}

}  // namespace

namespace {

// marks a body whose compound children listed in its userIndex3 have no friction
constexpr int kFrictionlessChildrenMarker = 0x7261636b;

// Bullet calls this for each new contact point of a body flagged CF_CUSTOM_MATERIAL_CALLBACK.
bool onContactAdded(btManifoldPoint& point, const btCollisionObjectWrapper* wrap0, int, int index0,
                    const btCollisionObjectWrapper* wrap1, int, int index1) {
  const btCollisionObject* a = wrap0->getCollisionObject();
  const btCollisionObject* b = wrap1->getCollisionObject();
  auto frictionless = [](const btCollisionObject* object, int index) {
    return object->getUserIndex2() == kFrictionlessChildrenMarker && index >= 0 && index < 31 &&
           (object->getUserIndex3() >> index & 1);
  };
  if (frictionless(a, index0) || frictionless(b, index1)) {
    point.m_combinedFriction = 0;
    point.m_combinedRollingFriction = 0;
    point.m_combinedSpinningFriction = 0;
    return true;
  }
  using Field = std::function<double(double, double)>;
  if (const auto* field = static_cast<const Field*>(a->getUserPointer())) {
    const btVector3& p = point.getPositionWorldOnA();
    point.m_combinedFriction = (*field)(p.x(), p.y()) * b->getFriction();
  } else if (const auto* field_b = static_cast<const Field*>(b->getUserPointer())) {
    const btVector3& p = point.getPositionWorldOnB();
    point.m_combinedFriction = (*field_b)(p.x(), p.y()) * a->getFriction();
  }
  return true;
}

}  // namespace

PhysicsWorld::Impl::Impl(const PhysicsSettings& settings) {
  gContactAddedCallback = onContactAdded;
  world.setGravity(toBt(settings.gravity));
  world.getSolverInfo().m_numIterations = settings.solver_iterations;
}

PhysicsWorld::Impl::~Impl() {
  for (auto& c : constraints) world.removeConstraint(c.get());
  for (Slot& s : slots)
    if (s.body) world.removeRigidBody(s.body.get());
}

std::unique_ptr<btRigidBody> PhysicsWorld::Impl::makeBody(const BodyDef& def,
                                                          btCollisionShape* shape) {
  btVector3 inertia(0, 0, 0);
  if (def.mass > 0) shape->calculateLocalInertia(def.mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(def.mass, nullptr, shape, inertia);
  info.m_startWorldTransform = toBt(def.pose);
  info.m_friction = def.friction;
  info.m_restitution = def.restitution;
  info.m_rollingFriction = def.rolling_friction;
  info.m_spinningFriction = def.spinning_friction;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearVelocity(toBt(def.linear_velocity));
  if (!def.allow_sleep) body->setActivationState(DISABLE_DEACTIVATION);
  return body;
}

BodyId PhysicsWorld::Impl::adopt(std::unique_ptr<btRigidBody> body,
                                 std::unique_ptr<btCollisionShape> shape,
                                 std::vector<std::unique_ptr<btCollisionShape>> children,
                                 ShapeInfo info, BodyRole role, int group, int mask) {
  uint32_t index;
  if (!free_slots.empty()) {
    index = free_slots.back();
    free_slots.pop_back();
  } else {
    index = static_cast<uint32_t>(slots.size());
    slots.emplace_back();
  }
  Slot& slot = slots[index];
  body->setUserIndex(static_cast<int>(index));
  world.addRigidBody(body.get(), group, mask);
  slot.body = std::move(body);
  slot.shape = std::move(shape);
  slot.child_shapes = std::move(children);
  slot.info = std::move(info);
  slot.role = role;
  slot.group = group;
  slot.mask = mask;
  slot.mass = slot.body->getMass();
  return BodyId{index, slot.generation};
}

btTypedConstraint* PhysicsWorld::Impl::addConstraint(std::unique_ptr<btTypedConstraint> constraint,
                                                     bool disable_collisions) {
  world.addConstraint(constraint.get(), disable_collisions);
  constraints.push_back(std::move(constraint));
  return constraints.back().get();
}

btRigidBody* PhysicsWorld::Impl::rigidBody(BodyId id) const {
  if (id.index >= slots.size()) return nullptr;
  const Slot& slot = slots[id.index];
  return slot.generation == id.generation ? slot.body.get() : nullptr;
}

PhysicsWorld::PhysicsWorld(const PhysicsSettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {}

PhysicsWorld::~PhysicsWorld() = default;

BodyId PhysicsWorld::createBox(const BodyDef& def, const Vec3& half_extents) {
  auto shape = std::make_unique<btBoxShape>(toBt(half_extents));
  ShapeInfo info{ShapeKind::Box, half_extents, 0.0, {}};
  auto body = Impl::makeBody(def, shape.get());
  return impl_->adopt(std::move(body), std::move(shape), {}, std::move(info), def.role, def.group,
                      def.mask);
}

BodyId PhysicsWorld::createSphere(const BodyDef& def, double radius) {
  auto shape = std::make_unique<btSphereShape>(radius);
  ShapeInfo info{ShapeKind::Sphere, Vec3::Constant(radius), radius, {}};
  auto body = Impl::makeBody(def, shape.get());
  return impl_->adopt(std::move(body), std::move(shape), {}, std::move(info), def.role, def.group,
                      def.mask);
}

BodyId PhysicsWorld::createConvexHull(const BodyDef& def, const std::vector<Vec3>& points) {
  auto shape = std::make_unique<btConvexHullShape>();
  for (const Vec3& p : points) shape->addPoint(toBt(p), false);
  shape->recalcLocalAabb();
  shape->setMargin(hullMargin(points));
  ShapeInfo info{ShapeKind::ConvexHull, Vec3::Zero(), 0.0, points};
  auto body = Impl::makeBody(def, shape.get());
  return impl_->adopt(std::move(body), std::move(shape), {}, std::move(info), def.role, def.group,
                      def.mask);
}

BodyId PhysicsWorld::createHeightfield(const Heightfield& field, double friction) {
  auto [lo, hi] = field.range();
  // Bullet centres a heightfield on the middle of its height range, so the body sits there.
  std::vector<double> heights = field.heights;
  auto shape = std::make_unique<btHeightfieldTerrainShape>(field.columns, field.rows,
                                                           heights.data(), lo, hi, 2, false);
  shape->setLocalScaling(btVector3(field.spacing, field.spacing, 1.0));
  shape->buildAccelerator();
  BodyDef def;
  def.role = BodyRole::Terrain;
  def.friction = friction;
  def.group = kGroupStatic;
  def.mask = kGroupAll;  // static pairs are skipped anyway; queries of any group hit it
  def.pose.position = Vec3(0, 0, 0.5 * (lo + hi));
  auto body = Impl::makeBody(def, shape.get());
  ShapeInfo info{
      ShapeKind::Heightfield, Vec3(field.width() / 2, field.depth() / 2, (hi - lo) / 2), 0.0, {}};
  BodyId id = impl_->adopt(std::move(body), std::move(shape), {}, std::move(info), def.role,
                           def.group, def.mask);
  impl_->slots[id.index].heights = std::move(heights);
  return id;
}

void PhysicsWorld::setGroundFriction(BodyId id, std::function<double(double, double)> friction) {
  btRigidBody* body = impl_->rigidBody(id);
  if (!body) return;
  auto& field = impl_->slots[id.index].ground_friction;
  field = std::make_unique<std::function<double(double, double)>>(std::move(friction));
  body->setUserPointer(field.get());
  body->setCollisionFlags(body->getCollisionFlags() |
                          btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
}

void PhysicsWorld::setFrictionlessChildren(BodyId id, uint32_t child_mask) {
  btRigidBody* body = impl_->rigidBody(id);
  if (!body) return;
  body->setCollisionFlags(body->getCollisionFlags() |
                          btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  body->setUserIndex2(kFrictionlessChildrenMarker);
  body->setUserIndex3(int(child_mask & 0x7fffffffu));
}

void PhysicsWorld::destroyBody(BodyId id) {
  btRigidBody* body = impl_->rigidBody(id);
  if (!body) return;
  // ropes only point into `constraints`: forget them before those constraints are freed
  for (btTypedConstraint*& rope : impl_->ropes)
    if (rope && (&rope->getRigidBodyA() == body || &rope->getRigidBodyB() == body)) rope = nullptr;
  auto& constraints = impl_->constraints;
  for (auto it = constraints.begin(); it != constraints.end();) {
    if (&(*it)->getRigidBodyA() == body || &(*it)->getRigidBodyB() == body) {
      impl_->world.removeConstraint(it->get());
      it = constraints.erase(it);
    } else {
      ++it;
    }
  }
  impl_->world.removeRigidBody(body);
  Impl::Slot& slot = impl_->slots[id.index];
  const uint32_t next_generation = slot.generation + 1;
  slot = Impl::Slot();
  slot.generation = next_generation;
  impl_->free_slots.push_back(id.index);
}

bool PhysicsWorld::exists(BodyId id) const {
  return impl_->rigidBody(id) != nullptr;
}

Pose PhysicsWorld::pose(BodyId id) const {
  const btRigidBody* body = impl_->rigidBody(id);
  return body ? fromBt(body->getWorldTransform()) : Pose{};
}

Vec3 PhysicsWorld::linearVelocity(BodyId id) const {
  const btRigidBody* body = impl_->rigidBody(id);
  return body ? fromBt(body->getLinearVelocity()) : Vec3::Zero();
}

Vec3 PhysicsWorld::angularVelocity(BodyId id) const {
  const btRigidBody* body = impl_->rigidBody(id);
  return body ? fromBt(body->getAngularVelocity()) : Vec3::Zero();
}

void PhysicsWorld::teleport(BodyId id, const Pose& pose, const Vec3& linear_velocity,
                            const Vec3& angular_velocity) {
  btRigidBody* body = impl_->rigidBody(id);
  if (!body) return;
  body->setWorldTransform(toBt(pose));
  body->setInterpolationWorldTransform(body->getWorldTransform());
  body->setLinearVelocity(toBt(linear_velocity));
  body->setAngularVelocity(toBt(angular_velocity));
  body->setInterpolationLinearVelocity(body->getLinearVelocity());
  body->setInterpolationAngularVelocity(body->getAngularVelocity());
  body->clearForces();
  body->activate(true);
  // contacts computed at the old pose would push the body on the next step
  impl_->world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
      body->getBroadphaseHandle(), &impl_->dispatcher);
  impl_->world.updateSingleAabb(body);
}

void PhysicsWorld::setLinearVelocity(BodyId id, const Vec3& velocity) {
  if (btRigidBody* body = impl_->rigidBody(id)) {
    body->setLinearVelocity(toBt(velocity));
    body->activate(true);
  }
}

void PhysicsWorld::step(double dt) {
  // maxSubSteps = 0 makes Bullet take exactly one step of dt: no accumulator, no interpolation
  impl_->world.stepSimulation(dt, 0);
}

RayHit PhysicsWorld::rayCast(const Vec3& from, const Vec3& to, int mask) const {
  btCollisionWorld::ClosestRayResultCallback callback(toBt(from), toBt(to));
  callback.m_collisionFilterMask = mask;
  callback.m_collisionFilterGroup = kGroupAll;
  impl_->world.rayTest(toBt(from), toBt(to), callback);
  RayHit hit;
  if (!callback.hasHit()) return hit;
  hit.hit = true;
  hit.point = fromBt(callback.m_hitPointWorld);
  hit.normal = fromBt(callback.m_hitNormalWorld);
  hit.fraction = callback.m_closestHitFraction;
  const auto index = static_cast<uint32_t>(callback.m_collisionObject->getUserIndex());
  if (index < impl_->slots.size()) hit.body = BodyId{index, impl_->slots[index].generation};
  return hit;
}

namespace {

BodyId idOf(const PhysicsWorld::Impl& impl, const btCollisionObject* object) {
  const auto index = static_cast<uint32_t>(object->getUserIndex());
  return index < impl.slots.size() ? BodyId{index, impl.slots[index].generation} : BodyId{};
}

}  // namespace

std::vector<ContactImpulse> PhysicsWorld::contactImpulses(double min_impulse) const {
  std::vector<ContactImpulse> out;
  const int manifolds = impl_->dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = impl_->dispatcher.getManifoldByIndexInternal(m);
    ContactImpulse contact;
    double largest = -1;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      contact.impulse += point.getAppliedImpulse();
      if (point.getAppliedImpulse() > largest) {
        largest = point.getAppliedImpulse();
        contact.point = fromBt(point.getPositionWorldOnB());
        contact.child_a = point.m_index0;
        contact.child_b = point.m_index1;
      }
    }
    if (manifold->getNumContacts() == 0 || contact.impulse < min_impulse) continue;
    contact.a = idOf(*impl_, manifold->getBody0());
    contact.b = idOf(*impl_, manifold->getBody1());
    out.push_back(contact);
  }
  return out;
}

std::vector<BodyId> PhysicsWorld::overlapBox(const Pose& pose, const Vec3& half_extents,
                                             int mask) const {
  btBoxShape shape(toBt(half_extents));
  btCollisionObject probe;
  probe.setCollisionShape(&shape);
  probe.setWorldTransform(toBt(pose));
  struct Collector : btCollisionWorld::ContactResultCallback {
    const PhysicsWorld::Impl* impl;
    std::vector<BodyId> found;
    btScalar addSingleResult(btManifoldPoint&, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      for (const btCollisionObjectWrapper* w : {a, b}) {
        const BodyId id = idOf(*impl, w->getCollisionObject());
        if (id.valid() && std::find(found.begin(), found.end(), id) == found.end())
          found.push_back(id);
      }
      return 0;
    }
  } collector;
  collector.impl = impl_.get();
  collector.m_collisionFilterGroup = kGroupAll;
  collector.m_collisionFilterMask = mask;
  impl_->world.contactTest(&probe, collector);
  return collector.found;
}

RopeId PhysicsWorld::createRope(BodyId a, const Vec3& anchor_a, BodyId b, const Vec3& anchor_b,
                                double length) {
  btRigidBody* body_a = impl_->rigidBody(a);
  btRigidBody* body_b = impl_->rigidBody(b);
  if (!body_a || !body_b) return {};
  // anchors are given in the bodies' frames, which are their centres of mass here
  auto rope =
      std::make_unique<RopeConstraint>(*body_a, toBt(anchor_a), *body_b, toBt(anchor_b), length);
  rope->enableFeedback(true);  // getAppliedImpulse() reads the solver's impulse back
  body_a->activate(true);
  body_b->activate(true);
  impl_->ropes.push_back(impl_->addConstraint(std::move(rope), false));
  return RopeId{static_cast<uint32_t>(impl_->ropes.size() - 1)};
}

void PhysicsWorld::destroyRope(RopeId id) {
  if (id.index >= impl_->ropes.size() || !impl_->ropes[id.index]) return;
  btTypedConstraint* rope = impl_->ropes[id.index];
  impl_->world.removeConstraint(rope);
  auto& owned = impl_->constraints;
  owned.erase(std::find_if(owned.begin(), owned.end(), [&](auto& c) { return c.get() == rope; }));
  impl_->ropes[id.index] = nullptr;
}

RopeState PhysicsWorld::ropeState(RopeId id) const {
  RopeState state;
  if (id.index >= impl_->ropes.size() || !impl_->ropes[id.index]) return state;
  const auto* rope = static_cast<const RopeConstraint*>(impl_->ropes[id.index]);
  state.anchor_a = fromBt(rope->worldAnchorA());
  state.anchor_b = fromBt(rope->worldAnchorB());
  state.length = rope->length();
  state.distance = (state.anchor_b - state.anchor_a).norm();
  // the solver's impulse of the last step over that step's length is the rope's pull
  state.tension =
      std::max(0.0, rope->getAppliedImpulse()) / impl_->world.getSolverInfo().m_timeStep;
  return state;
}

void PhysicsWorld::setCarried(BodyId id, bool carried) {
  btRigidBody* body = impl_->rigidBody(id);
  if (!body) return;
  Impl::Slot& slot = impl_->slots[id.index];
  // Bullet files a body as static, dynamic or kinematic when it is added: re-add it to change
  impl_->world.removeRigidBody(body);
  if (carried) {
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT |
                            btCollisionObject::CF_NO_CONTACT_RESPONSE);
    body->setMassProps(0, btVector3(0, 0, 0));
    body->setLinearVelocity(btVector3(0, 0, 0));
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->setActivationState(DISABLE_DEACTIVATION);
    impl_->world.addRigidBody(body, slot.group, 0);
  } else {
    body->setCollisionFlags(
        body->getCollisionFlags() &
        ~(btCollisionObject::CF_KINEMATIC_OBJECT | btCollisionObject::CF_NO_CONTACT_RESPONSE));
    btVector3 inertia(0, 0, 0);
    if (slot.mass > 0) slot.shape->calculateLocalInertia(slot.mass, inertia);
    body->setMassProps(slot.mass, inertia);
    body->updateInertiaTensor();
    body->forceActivationState(ACTIVE_TAG);
    impl_->world.addRigidBody(body, slot.group, slot.mask);
  }
}

double PhysicsWorld::mass(BodyId id) const {
  const btRigidBody* body = impl_->rigidBody(id);
  return body ? body->getMass() : 0.0;
}

uint64_t PhysicsWorld::stateHash() const {
  StateHasher hasher;
  for (const Impl::Slot& slot : impl_->slots) {
    if (!slot.body) continue;
    const btTransform& t = slot.body->getWorldTransform();
    for (int i = 0; i < 3; ++i) {
      hasher.add(t.getOrigin()[i]);
      for (int j = 0; j < 3; ++j) hasher.add(t.getBasis()[i][j]);
      hasher.add(slot.body->getLinearVelocity()[i]);
      hasher.add(slot.body->getAngularVelocity()[i]);
    }
  }
  return hasher.value();
}

std::vector<BodyId> PhysicsWorld::unstableBodies(double max_linear_speed,
                                                 double max_angular_speed) const {
  std::vector<BodyId> out;
  for (uint32_t i = 0; i < impl_->slots.size(); ++i) {
    const Impl::Slot& slot = impl_->slots[i];
    if (!slot.body || slot.body->isStaticObject()) continue;
    const btVector3& v = slot.body->getLinearVelocity();
    const btVector3& w = slot.body->getAngularVelocity();
    // the negated comparisons are also true for NaN
    if (!finite(slot.body->getWorldTransform()) || !finite(v) || !finite(w) ||
        !(v.length() <= max_linear_speed) || !(w.length() <= max_angular_speed))
      out.push_back(BodyId{i, slot.generation});
  }
  return out;
}

int PhysicsWorld::bodyCount() const {
  return static_cast<int>(impl_->slots.size() - impl_->free_slots.size());
}

int PhysicsWorld::awakeBodyCount() const {
  int awake = 0;
  for (const Impl::Slot& slot : impl_->slots)
    if (slot.body && !slot.body->isStaticObject() && slot.body->isActive()) ++awake;
  return awake;
}

void PhysicsWorld::appendSnapshots(std::vector<BodySnapshot>& out,
                                   std::initializer_list<BodyRole> roles) const {
  for (uint32_t i = 0; i < impl_->slots.size(); ++i) {
    const Impl::Slot& slot = impl_->slots[i];
    if (!slot.body || std::find(roles.begin(), roles.end(), slot.role) == roles.end()) continue;
    out.push_back(BodySnapshot{i, slot.role, &slot.info, fromBt(slot.body->getWorldTransform()),
                               slot.body->isActive(), nullptr});
  }
}

}  // namespace rcvsim
