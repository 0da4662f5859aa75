#include "rcvsim/physics/physics_world.h"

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

// Bullet scales a shape's contact-breaking distance with its size: for the 4 m chassis that is
// ~4 cm, which reaches under the track guards' 3 cm clearance and makes every step test them
// against the ground triangles below. A compound keeps the plain 2 cm default; its parts still
// collide wherever the ground rises to meet them.
class TightCompoundShape : public btCompoundShape {
 public:
  btScalar getContactBreakingThreshold(btScalar threshold) const override { return threshold; }
};

// Bullet calls this for each new contact point of a body flagged CF_CUSTOM_MATERIAL_CALLBACK.
bool onContactAdded(btManifoldPoint& point, const btCollisionObjectWrapper* wrap0, int, int index0,
                    const btCollisionObjectWrapper* wrap1, int, int index1) {
  const btCollisionObject* a = wrap0->getCollisionObject();
  const btCollisionObject* b = wrap1->getCollisionObject();
  const auto* material_a = static_cast<const ContactMaterial*>(a->getUserPointer());
  const auto* material_b = static_cast<const ContactMaterial*>(b->getUserPointer());
  // a compound child with its own friction decides the contact's friction
  auto ownChild = [&point](const ContactMaterial* m, int index, const btCollisionObject* other) {
    if (!m || index < 0 || index >= 31 || !(m->child_mask >> index & 1)) return false;
    point.m_combinedFriction = m->child_friction * other->getFriction();
    if (m->child_friction == 0) {
      point.m_combinedRollingFriction = 0;
      point.m_combinedSpinningFriction = 0;
    }
    return true;
  };
  if (ownChild(material_a, index0, b) || ownChild(material_b, index1, a)) return true;
  if (material_a && material_a->ground_friction) {
    const btVector3& p = point.getPositionWorldOnA();
    point.m_combinedFriction = material_a->ground_friction(p.x(), p.y()) * b->getFriction();
  } else if (material_b && material_b->ground_friction) {
    const btVector3& p = point.getPositionWorldOnB();
    point.m_combinedFriction = material_b->ground_friction(p.x(), p.y()) * a->getFriction();
  }
  return true;
}

std::unique_ptr<btCollisionShape> makeConvexShape(const ShapeInfo& info) {
  switch (info.kind) {
    case ShapeKind::Box:
      return std::make_unique<btBoxShape>(toBt(info.half_extents));
    case ShapeKind::Sphere:
      return std::make_unique<btSphereShape>(info.radius);
    case ShapeKind::ConvexHull: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Vec3& p : info.hull_points) hull->addPoint(toBt(p), false);
      hull->recalcLocalAabb();
      hull->setMargin(info.margin > 0 ? info.margin : hullMargin(info.hull_points));
      return hull;
    }
    case ShapeKind::Heightfield:
    case ShapeKind::Compound:
      break;
  }
  return nullptr;
}

bool finiteSettings(const PhysicsSettings& s) {
  return s.gravity.allFinite() && s.solver_iterations >= 1 && s.solver_iterations <= 1000;
}

}  // namespace

PhysicsWorld::Impl::Impl(const PhysicsSettings& s) : settings(s) {
  RCVSIM_ASSERT(finiteSettings(s), "physics settings must be finite, with 1..1000 iterations");
  gContactAddedCallback = onContactAdded;
  // left out, every pair takes Bullet's own algorithm (tests/physics/custom_collision_test.cpp)
  if (s.custom_collision) {
    dispatcher.registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, TERRAIN_SHAPE_PROXYTYPE,
                                           &sphere_heightfield);
    dispatcher.registerCollisionCreateFunc(TERRAIN_SHAPE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE,
                                           &heightfield_sphere);
    for (int convex : {BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE}) {
      dispatcher.registerCollisionCreateFunc(convex, TERRAIN_SHAPE_PROXYTYPE, &convex_heightfield);
      dispatcher.registerCollisionCreateFunc(TERRAIN_SHAPE_PROXYTYPE, convex, &heightfield_convex);
    }
    dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE,
                                           &hull_pair);
  }
  world.setGravity(toBt(s.gravity));
  btContactSolverInfo& solver_info = world.getSolverInfo();
  solver_info.m_numIterations = s.solver_iterations;
  if (s.two_friction_directions) solver_info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  if (s.randomize_constraint_order) solver_info.m_solverMode |= SOLVER_RANDMIZE_ORDER;
  // belts give their contacts friction directions and motion; every other contact's are still
  // made afresh each step (Bullet keeps only those it made with SOLVER_DISABLE_VELOCITY_...)
  solver_info.m_solverMode |= SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
}

PhysicsWorld::Impl::~Impl() {
  for (auto& c : constraints) world.removeConstraint(c.get());
  for (Slot& s : slots)
    if (s.body) world.removeRigidBody(s.body.get());
}

btRigidBody* PhysicsWorld::Impl::rigidBody(BodyId id) const {
  if (id.index >= slots.size()) return nullptr;
  const Slot& slot = slots[id.index];
  return slot.generation == id.generation ? slot.body.get() : nullptr;
}

btRigidBody* PhysicsWorld::Impl::live(BodyId id) const {
  btRigidBody* body = rigidBody(id);
  RCVSIM_ASSERT(body, "stale or invalid body id");
  return body;
}

BodyId PhysicsWorld::Impl::idOf(const btCollisionObject* object) const {
  const auto index = static_cast<uint32_t>(object->getUserIndex());
  return index < slots.size() ? BodyId{index, slots[index].generation} : BodyId{};
}

btTypedConstraint* PhysicsWorld::Impl::addConstraint(std::unique_ptr<btTypedConstraint> constraint,
                                                     bool disable_collisions) {
  world.addConstraint(constraint.get(), disable_collisions);
  constraints.push_back(std::move(constraint));
  return constraints.back().get();
}

btCollisionShape* PhysicsWorld::Impl::btShape(ShapeId id) const {
  RCVSIM_ASSERT(id.index < shapes.size(), "unregistered shape id");
  return shapes[id.index].get();
}

PhysicsWorld::PhysicsWorld(const PhysicsSettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {}

PhysicsWorld::~PhysicsWorld() = default;

const PhysicsSettings& PhysicsWorld::settings() const {
  return impl_->settings;
}

ShapeId PhysicsWorld::addShape(ShapeInfo info) {
  std::unique_ptr<btCollisionShape> shape;
  if (info.kind == ShapeKind::Compound) {
    auto compound = std::make_unique<TightCompoundShape>();
    for (const CompoundChild& child : info.children)
      compound->addChildShape(toBt(child.pose), impl_->btShape(child.shape));
    shape = std::move(compound);
  } else {
    RCVSIM_ASSERT(info.kind != ShapeKind::Heightfield, "heightfields come from createHeightfield");
    shape = makeConvexShape(info);
  }
  impl_->shapes.push_back(std::move(shape));
  impl_->shape_infos.push_back(std::move(info));
  return ShapeId{uint32_t(impl_->shapes.size() - 1)};
}

const std::vector<ShapeInfo>& PhysicsWorld::shapes() const {
  return impl_->shape_infos;
}

BodyId PhysicsWorld::createBody(const BodyDef& def, ShapeId shape_id) {
  RCVSIM_ASSERT(def.pose.position.allFinite() && def.pose.orientation.coeffs().allFinite() &&
                    std::isfinite(def.mass) && def.mass >= 0 && def.linear_velocity.allFinite() &&
                    std::isfinite(def.friction) && def.anisotropic_friction.allFinite(),
                "body definition must be finite with a non-negative mass");
  btCollisionShape* shape = impl_->btShape(shape_id);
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
  if (def.inertia_box) {
    // a compound's own inertia is its bounding box's; the vehicle's outline is a better guess
    btVector3 box_inertia;
    btBoxShape(toBt(*def.inertia_box)).calculateLocalInertia(def.mass, box_inertia);
    body->setMassProps(def.mass, box_inertia);
  }
  if (def.anisotropic_friction != Vec3::Ones())
    body->setAnisotropicFriction(toBt(def.anisotropic_friction),
                                 btCollisionObject::CF_ANISOTROPIC_FRICTION);

  Impl& m = *impl_;
  uint32_t index;
  if (!m.free_slots.empty()) {
    index = m.free_slots.back();
    m.free_slots.pop_back();
  } else {
    index = static_cast<uint32_t>(m.slots.size());
    m.slots.emplace_back();
  }
  Impl::Slot& slot = m.slots[index];
  body->setUserIndex(static_cast<int>(index));
  m.world.addRigidBody(body.get(), def.group, def.mask);
  slot.body = std::move(body);
  slot.shape = shape_id;
  slot.role = def.role;
  slot.group = def.group;
  slot.mask = def.mask;
  slot.mass = slot.body->getMass();
  return BodyId{index, slot.generation};
}

BodyId PhysicsWorld::createBox(const BodyDef& def, const Vec3& half_extents) {
  return createBody(def, addShape(boxShape(half_extents)));
}

BodyId PhysicsWorld::createSphere(const BodyDef& def, double radius) {
  return createBody(def, addShape(sphereShape(radius)));
}

BodyId PhysicsWorld::createConvexHull(const BodyDef& def, const std::vector<Vec3>& points) {
  return createBody(def, addShape(hullShape(points)));
}

BodyId PhysicsWorld::createHeightfield(const Heightfield& field, double friction) {
  auto [lo, hi] = field.range();
  // Bullet keeps a pointer to the samples and centres the shape on the middle of its range
  auto& samples =
      impl_->heightfield_samples.emplace_back(std::make_unique<std::vector<double>>(field.heights));
  auto shape = std::make_unique<btHeightfieldTerrainShape>(field.columns, field.rows,
                                                           samples->data(), lo, hi, 2, false);
  shape->setLocalScaling(btVector3(field.spacing, field.spacing, 1.0));
  shape->buildAccelerator();
  impl_->shapes.push_back(std::move(shape));
  ShapeInfo info = boxShape(Vec3(field.width() / 2, field.depth() / 2, (hi - lo) / 2));
  info.kind = ShapeKind::Heightfield;
  impl_->shape_infos.push_back(std::move(info));
  BodyDef def;
  def.role = BodyRole::Terrain;
  def.friction = friction;
  def.group = kGroupStatic;
  def.mask = kGroupAll;  // static pairs are skipped anyway; queries of any group hit it
  def.pose.position = Vec3(0, 0, 0.5 * (lo + hi));
  return createBody(def, ShapeId{uint32_t(impl_->shapes.size() - 1)});
}

ContactMaterial& PhysicsWorld::Impl::material(BodyId id) {
  Slot& slot = slots[id.index];
  if (!slot.material) {
    slot.material = std::make_unique<ContactMaterial>();
    slot.body->setUserPointer(slot.material.get());
    slot.body->setCollisionFlags(slot.body->getCollisionFlags() |
                                 btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  }
  return *slot.material;
}

void PhysicsWorld::setGroundFriction(BodyId id, std::function<double(double, double)> friction) {
  if (impl_->live(id)) impl_->material(id).ground_friction = std::move(friction);
}

void PhysicsWorld::setChildFriction(BodyId id, uint32_t child_mask, double friction) {
  RCVSIM_ASSERT(std::isfinite(friction) && friction >= 0, "friction must be finite, not negative");
  if (!impl_->live(id)) return;
  ContactMaterial& material = impl_->material(id);
  material.child_mask = child_mask & 0x7fffffffu;
  material.child_friction = friction;
}

void PhysicsWorld::destroyBody(BodyId id) {
  btRigidBody* body = impl_->rigidBody(id);
  if (!body) return;
  auto touches = [body](const btTypedConstraint* c) {
    return &c->getRigidBodyA() == body || &c->getRigidBodyB() == body;
  };
  // ropes and hinges only point into `constraints`: forget them before those are freed
  for (btTypedConstraint*& rope : impl_->ropes)
    if (rope && touches(rope)) rope = nullptr;
  for (btHingeConstraint*& hinge : impl_->hinges)
    if (hinge && touches(hinge)) hinge = nullptr;
  auto& constraints = impl_->constraints;
  for (auto it = constraints.begin(); it != constraints.end();) {
    if (touches(it->get())) {
      impl_->world.removeConstraint(it->get());
      it = constraints.erase(it);
    } else {
      ++it;
    }
  }
  for (Belt& belt : impl_->belts)
    if (belt.body == body) belt.body = nullptr;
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
  const btRigidBody* body = impl_->live(id);
  return body ? fromBt(body->getWorldTransform()) : Pose{};
}

Vec3 PhysicsWorld::toWorldDirection(BodyId id, const Vec3& local) const {
  const btRigidBody* body = impl_->live(id);
  return body ? fromBt(body->getWorldTransform().getBasis() * toBt(local)) : local;
}

Vec3 PhysicsWorld::linearVelocity(BodyId id) const {
  const btRigidBody* body = impl_->live(id);
  return body ? fromBt(body->getLinearVelocity()) : Vec3::Zero();
}

Vec3 PhysicsWorld::angularVelocity(BodyId id) const {
  const btRigidBody* body = impl_->live(id);
  return body ? fromBt(body->getAngularVelocity()) : Vec3::Zero();
}

Vec3 PhysicsWorld::velocityAt(BodyId id, const Vec3& offset) const {
  const btRigidBody* body = impl_->live(id);
  return body ? fromBt(body->getVelocityInLocalPoint(toBt(offset))) : Vec3::Zero();
}

void PhysicsWorld::teleport(BodyId id, const Pose& pose, const Vec3& linear_velocity,
                            const Vec3& angular_velocity) {
  btRigidBody* body = impl_->live(id);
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
  if (btRigidBody* body = impl_->live(id)) {
    body->setLinearVelocity(toBt(velocity));
    body->activate(true);
  }
}

void PhysicsWorld::applyForce(BodyId id, const Vec3& force, const Vec3& offset) {
  if (btRigidBody* body = impl_->live(id)) body->applyForce(toBt(force), toBt(offset));
}

void PhysicsWorld::applyTorque(BodyId id, const Vec3& torque) {
  if (btRigidBody* body = impl_->live(id)) body->applyTorque(toBt(torque));
}

JointId PhysicsWorld::createHinge(const HingeDef& def) {
  btRigidBody* a = impl_->live(def.a);
  btRigidBody* b = impl_->live(def.b);
  if (!a || !b) return {};
  auto hinge = std::make_unique<btHingeConstraint>(*a, *b, toBt(def.pivot_a), toBt(def.pivot_b),
                                                   toBt(def.axis_a), toBt(def.axis_b));
  auto* added = static_cast<btHingeConstraint*>(
      impl_->addConstraint(std::move(hinge), !def.collide_connected));
  impl_->hinges.push_back(added);
  return JointId{uint32_t(impl_->hinges.size() - 1)};
}

namespace {

btHingeConstraint* liveHinge(const PhysicsWorld::Impl& impl, JointId id) {
  btHingeConstraint* hinge = id.index < impl.hinges.size() ? impl.hinges[id.index] : nullptr;
  RCVSIM_ASSERT(hinge, "stale or invalid joint id");
  return hinge;
}

}  // namespace

void PhysicsWorld::setHingeMotor(JointId id, double target_speed, double max_impulse) {
  if (btHingeConstraint* hinge = liveHinge(*impl_, id))
    hinge->enableAngularMotor(true, target_speed, max_impulse);
}

void PhysicsWorld::setHingeLimits(JointId id, double lower, double upper) {
  if (btHingeConstraint* hinge = liveHinge(*impl_, id)) hinge->setLimit(lower, upper);
}

double PhysicsWorld::hingeAngle(JointId id) const {
  btHingeConstraint* hinge = liveHinge(*impl_, id);
  return hinge ? hinge->getHingeAngle() : 0.0;
}

BeltId PhysicsWorld::createBelt(const BeltDef& def) {
  const btRigidBody* body = impl_->live(def.body);
  RCVSIM_ASSERT(body && body->getCollisionShape()->isCompound(), "a belt needs a compound body");
  RCVSIM_ASSERT(impl_->settings.two_friction_directions,
                "a belt needs a world with two friction directions (its grip across it)");
  RCVSIM_ASSERT(def.axle.allFinite() && def.axle.norm() > 0, "a belt needs an axle");
  RCVSIM_ASSERT(std::isfinite(def.lateral_friction_scale) && def.lateral_friction_scale >= 0,
                "a belt's lateral friction scale must be finite, not negative");
  RCVSIM_ASSERT(std::isfinite(def.contact_stiffness) && def.contact_stiffness >= 0 &&
                    std::isfinite(def.contact_damping) && def.contact_damping >= 0,
                "a belt's contact stiffness and damping must be finite, not negative");
  Belt belt;
  belt.body = body;
  belt.child_mask = def.child_mask & 0x7fffffffu;
  belt.axle = toBt(def.axle.normalized());
  belt.lateral_friction_scale = def.lateral_friction_scale;
  belt.contact_stiffness = def.contact_stiffness;
  belt.contact_damping = def.contact_damping;
  const BeltId id{uint32_t(impl_->belts.size())};
  impl_->belts.push_back(belt);
  impl_->material(def.body).belts.push_back(id.index);
  return id;
}

void PhysicsWorld::driveBelt(BeltId id, double speed, double max_force) {
  RCVSIM_ASSERT(id.index < impl_->belts.size(), "invalid belt id");
  RCVSIM_ASSERT(std::isfinite(speed) && std::isfinite(max_force) && max_force >= 0,
                "a belt's speed and force must be finite, its force not negative");
  impl_->belts[id.index].speed = speed;
  impl_->belts[id.index].max_force = max_force;
}

double PhysicsWorld::beltLoad(BeltId id) const {
  RCVSIM_ASSERT(id.index < impl_->belts.size(), "invalid belt id");
  const Belt& belt = impl_->belts[id.index];
  return belt.body ? belt.load : 0.0;
}

void PhysicsWorld::step(double dt) {
  RCVSIM_ASSERT(std::isfinite(dt) && dt > 0, "a step needs a positive, finite length");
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
  hit.body = impl_->idOf(callback.m_collisionObject);
  return hit;
}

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
    contact.a = impl_->idOf(manifold->getBody0());
    contact.b = impl_->idOf(manifold->getBody1());
    out.push_back(contact);
  }
  return out;
}

std::vector<Vec3> PhysicsWorld::normalImpulses(std::span<const BodyId> bodies) const {
  std::vector<Vec3> impulse(bodies.size(), Vec3::Zero());
  // each asked body's place in `bodies` by its slot, so a pass over the manifolds (thousands
  // among rubble) looks each of its two bodies up once
  std::vector<int> asked(impl_->slots.size(), -1);
  for (size_t i = 0; i < bodies.size(); ++i) {
    impl_->live(bodies[i]);
    asked[bodies[i].index] = int(i);
  }
  auto place = [&](const btCollisionObject* body) {
    const auto slot = static_cast<size_t>(body->getUserIndex());
    return slot < asked.size() ? asked[slot] : -1;
  };
  const int manifolds = impl_->dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = impl_->dispatcher.getManifoldByIndexInternal(m);
    const int first = place(manifold->getBody0()), second = place(manifold->getBody1());
    if (first < 0 && second < 0) continue;
    // Bullet's normal points from body 1 to body 0: it pushes body 0 along it
    btVector3 total(0, 0, 0);
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      total += point.m_normalWorldOnB * point.getAppliedImpulse();
    }
    if (first >= 0) impulse[size_t(first)] += fromBt(total);
    if (second >= 0) impulse[size_t(second)] -= fromBt(total);
  }
  return impulse;
}

std::vector<ContactPoint> PhysicsWorld::contactPoints(BodyId id) const {
  std::vector<ContactPoint> out;
  const btRigidBody* body = impl_->live(id);
  for (int m = 0; m < impl_->dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = impl_->dispatcher.getManifoldByIndexInternal(m);
    const bool first = manifold->getBody0() == body;
    if (!first && manifold->getBody1() != body) continue;
    const BodyId other = impl_->idOf(first ? manifold->getBody1() : manifold->getBody0());
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      // Bullet's normal points from body 1 to body 0: it pushes body 0 along it
      const btVector3 normal = first ? point.m_normalWorldOnB : -point.m_normalWorldOnB;
      out.push_back({other, first ? point.m_index0 : point.m_index1, point.m_combinedFriction,
                     point.getAppliedImpulse(),
                     fromBt(first ? point.getPositionWorldOnA() : point.getPositionWorldOnB()),
                     fromBt(normal), point.getDistance()});
    }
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
        const BodyId id = impl->idOf(w->getCollisionObject());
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
  btRigidBody* body_a = impl_->live(a);
  btRigidBody* body_b = impl_->live(b);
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
  btRigidBody* body = impl_->live(id);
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
    if (slot.mass > 0) impl_->btShape(slot.shape)->calculateLocalInertia(slot.mass, inertia);
    body->setMassProps(slot.mass, inertia);
    body->updateInertiaTensor();
    body->forceActivationState(ACTIVE_TAG);
    impl_->world.addRigidBody(body, slot.group, slot.mask);
  }
}

double PhysicsWorld::mass(BodyId id) const {
  const btRigidBody* body = impl_->live(id);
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

BodyRole PhysicsWorld::role(BodyId id) const {
  impl_->live(id);
  return id.index < impl_->slots.size() ? impl_->slots[id.index].role : BodyRole::Obstacle;
}

BodySnapshot PhysicsWorld::snapshotOf(BodyId id) const {
  BodySnapshot snapshot;
  snapshot.id = id;
  const btRigidBody* body = impl_->live(id);
  if (!body) return snapshot;
  const Impl::Slot& slot = impl_->slots[id.index];
  snapshot.role = slot.role;
  snapshot.shape = slot.shape;
  snapshot.pose = fromBt(body->getWorldTransform());
  snapshot.awake = body->isActive();
  return snapshot;
}

void PhysicsWorld::appendSnapshots(std::vector<BodySnapshot>& out,
                                   std::initializer_list<BodyRole> roles) const {
  for (uint32_t i = 0; i < impl_->slots.size(); ++i) {
    const Impl::Slot& slot = impl_->slots[i];
    if (!slot.body || std::find(roles.begin(), roles.end(), slot.role) == roles.end()) continue;
    out.push_back(snapshotOf(BodyId{i, slot.generation}));
  }
}

}  // namespace rcvsim
