// Internal: Bullet-level access to a PhysicsWorld, for src/physics and the vehicle rig only.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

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

struct PhysicsWorld::Impl {
  struct Slot {
    std::unique_ptr<btRigidBody> body;                            ///< null while the slot is free
    std::unique_ptr<btCollisionShape> shape;                      ///< root shape
    std::vector<std::unique_ptr<btCollisionShape>> child_shapes;  ///< compound children
    std::vector<double> heights;  ///< heightfield samples Bullet points into
    ShapeInfo info;               ///< shape description for snapshots
    /// friction over the ground (setGroundFriction); Bullet's user pointer points at it
    std::unique_ptr<std::function<double(double, double)>> ground_friction;
    BodyRole role = BodyRole::Obstacle;
    uint32_t generation = 0;
    int group = 0, mask = 0;  ///< collision filter, restored after carrying
    double mass = 0;          ///< restored after carrying
  };

  explicit Impl(const PhysicsSettings& settings);
  ~Impl();

  /// Takes ownership of a body Bullet-side built elsewhere (the vehicle rig) and adds it.
  BodyId adopt(std::unique_ptr<btRigidBody> body, std::unique_ptr<btCollisionShape> shape,
               std::vector<std::unique_ptr<btCollisionShape>> children, ShapeInfo info,
               BodyRole role, int group, int mask);
  /// Adds a constraint the world owns; it is removed with either of its bodies.
  btTypedConstraint* addConstraint(std::unique_ptr<btTypedConstraint> constraint,
                                   bool disable_collisions_between_linked_bodies);
  /// The Bullet body of a live id, or null.
  btRigidBody* rigidBody(BodyId id) const;
  /// Builds a rigid body with the def's material and sleep settings (not yet in the world).
  static std::unique_ptr<btRigidBody> makeBody(const BodyDef& def, btCollisionShape* shape);

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<Slot> slots;
  std::vector<uint32_t> free_slots;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;
  std::vector<btTypedConstraint*> ropes;  ///< owned by `constraints`; null where removed
};

}  // namespace rcvsim
