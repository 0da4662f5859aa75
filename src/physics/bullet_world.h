// Internal to src/physics: Bullet's side of a PhysicsWorld.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

#include "belt_solver.h"
#include "heightfield_collision.h"
#include "hull_collision.h"
#include "rcvsim/core/assert.h"
#include "rcvsim/physics/physics_world.h"

// Debian ships Bullet in float and double precision; headers and library must agree or the
// program links and then corrupts memory. CMake takes the double build through pkg-config.
static_assert(
    sizeof(btScalar) == sizeof(double),
    "rcvsim is built against Bullet's double-precision build (pkg-config bullet-float64)");

namespace rcvsim {

inline btVector3 toBt(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
inline Vec3 fromBt(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
inline btQuaternion toBt(const Quat& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}
inline Quat fromBt(const btQuaternion& q) {
  return Quat(q.w(), q.x(), q.y(), q.z());
}
inline btTransform toBt(const Pose& p) {
  return btTransform(toBt(p.orientation), toBt(p.position));
}
inline Pose fromBt(const btTransform& t) {
  return {fromBt(t.getOrigin()), fromBt(t.getRotation())};
}

/// Bullet's default collision setup, with room in its pool for rcvsim's own algorithms.
inline btDefaultCollisionConstructionInfo collisionConstruction() {
  btDefaultCollisionConstructionInfo info;
  info.m_customCollisionAlgorithmMaxElementSize =
      int(std::max(largestHeightfieldAlgorithm(), hullPairAlgorithmSize()));
  return info;
}

/// How a body's contacts take their friction where Bullet's per-body friction is not enough;
/// Bullet's user pointer of the body points at it, and the contact-added callback reads it.
struct ContactMaterial {
  std::function<double(double x, double y)> ground_friction;  ///< friction over the ground
  uint32_t child_mask = 0;      ///< compound children with their own friction
  double child_friction = 0.0;  ///< their friction
  std::vector<uint32_t> belts;  ///< the body's belts, as indices into the world's
};

struct PhysicsWorld::Impl {
  struct Slot {
    std::unique_ptr<btRigidBody> body;          ///< null while the slot is free
    ShapeId shape;                              ///< its registered shape
    std::unique_ptr<ContactMaterial> material;  ///< null: Bullet's own friction rules
    BodyRole role = BodyRole::Obstacle;
    uint32_t generation = 0;
    int group = 0, mask = 0;  ///< collision filter, restored after carrying
    double mass = 0;          ///< restored after carrying
  };

  explicit Impl(const PhysicsSettings& settings);
  ~Impl();

  /// The Bullet body of a live id; asserts on a stale one (and returns null for it).
  btRigidBody* live(BodyId id) const;
  /// The Bullet body of an id, or null when it is stale.
  btRigidBody* rigidBody(BodyId id) const;
  /// The id of a body Bullet reports (invalid for one that is not ours).
  BodyId idOf(const btCollisionObject* object) const;
  /// Adds a constraint the world owns; it is removed with either of its bodies.
  btTypedConstraint* addConstraint(std::unique_ptr<btTypedConstraint> constraint,
                                   bool disable_collisions_between_linked_bodies);
  /// The body's contact material, made on first use (flags the body for the callback).
  ContactMaterial& material(BodyId id);
  /// Bullet's shape for a registered one.
  btCollisionShape* btShape(ShapeId id) const;

  PhysicsSettings settings;
  /// Bullet's configuration, its pool's elements large enough for rcvsim's algorithms
  btDefaultCollisionConfiguration collision_config{collisionConstruction()};
  SphereHeightfieldCreateFunc sphere_heightfield{false}, heightfield_sphere{true};
  ConvexHeightfieldCreateFunc convex_heightfield{false}, heightfield_convex{true};
  btGjkEpaPenetrationDepthSolver epa;
  HullPairCreateFunc hull_pair{&epa};
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  std::vector<Belt> belts;  ///< indexed by BeltId; the solver reads them
  BeltSolver solver{belts};
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  // shapes outlive the bodies that use them: declared first, destroyed last
  std::vector<ShapeInfo> shape_infos;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<std::vector<double>>> heightfield_samples;  ///< Bullet points in
  std::vector<Slot> slots;
  std::vector<uint32_t> free_slots;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;
  std::vector<btTypedConstraint*> ropes;   ///< owned by `constraints`; null where removed
  std::vector<btHingeConstraint*> hinges;  ///< owned by `constraints`; null where removed
};

/// Bullet's side of a world, for the parts of src/physics outside physics_world.cpp.
inline PhysicsWorld::Impl& bulletWorld(PhysicsWorld& world) {
  return *world.impl_;
}

}  // namespace rcvsim
