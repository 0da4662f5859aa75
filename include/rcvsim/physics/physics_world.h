// The physics world behind a small handle-based API; Bullet stays inside src/physics.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/sim/snapshot.h"
#include "rcvsim/world/heightfield.h"

namespace rcvsim {

/// Handle to a body; stale handles (of destroyed bodies) are detected, never dereferenced.
struct BodyId {
  uint32_t index = UINT32_MAX;  ///< slot in the world
  uint32_t generation = 0;      ///< bumped each time the slot is reused
  bool valid() const { return index != UINT32_MAX; }
  bool operator==(const BodyId&) const = default;
};

/// Collision groups: the vehicle's own bodies never collide with each other.
enum CollisionGroup : int {
  kGroupStatic = 1 << 0,   ///< terrain and fixed obstacles
  kGroupDynamic = 1 << 1,  ///< loose bodies
  kGroupVehicle = 1 << 2,  ///< the rig's chassis and wheels
  kGroupAll = -1,          ///< every group
};

/// How to make a body. Defaults give a static, frictional, non-bouncy body.
struct BodyDef {
  BodyRole role = BodyRole::Obstacle;   ///< what the body is for
  Pose pose;                            ///< initial pose of the body's centre of mass
  double mass = 0.0;                    ///< kg; zero makes the body static
  Vec3 linear_velocity = Vec3::Zero();  ///< initial velocity (m/s)
  double friction = 0.8;                ///< Coulomb friction coefficient
  double restitution = 0.0;             ///< bounciness
  double rolling_friction = 0.0;        ///< Bullet's rolling friction (lets piles come to rest)
  double spinning_friction = 0.0;       ///< Bullet's spinning friction
  bool allow_sleep = true;              ///< may the body be put to sleep when it rests
  int group = kGroupDynamic;            ///< collision group of the body
  int mask = kGroupAll;                 ///< groups it collides with
};

/// Where a ray hit.
struct RayHit {
  bool hit = false;             ///< false when nothing was hit
  Vec3 point = Vec3::Zero();    ///< hit point
  Vec3 normal = Vec3::UnitZ();  ///< surface normal at the hit
  double fraction = 1.0;        ///< 0 at `from`, 1 at `to`
  BodyId body;                  ///< body hit
};

/// Contact between two bodies in the last step, summed over its contact points.
struct ContactImpulse {
  BodyId a, b;                     ///< the two bodies
  int child_a = -1, child_b = -1;  ///< compound child index on each side, -1 when not compound
  double impulse = 0;              ///< sum of the normal impulses of the step (N s)
  Vec3 point = Vec3::Zero();       ///< a contact point (the one with the largest impulse)
};

/// Handle to a rope (a maximum-distance constraint between two anchors).
struct RopeId {
  uint32_t index = UINT32_MAX;  ///< slot in the world
  bool valid() const { return index != UINT32_MAX; }
};

/// A rope's state after a step.
struct RopeState {
  Vec3 anchor_a = Vec3::Zero();  ///< world position of the anchor on body a
  Vec3 anchor_b = Vec3::Zero();  ///< world position of the anchor on body b
  double length = 0;             ///< the rope's length: the anchors' largest allowed distance (m)
  double distance = 0;           ///< the anchors' distance now (m)
  double tension = 0;            ///< the rope's pull in the last step (N); zero while slack
};

/// Solver and world parameters.
struct PhysicsSettings {
  Vec3 gravity = {0.0, 0.0, -9.81};  ///< m/s^2
  int solver_iterations = 10;        ///< sequential-impulse iterations per step
};

/// A dynamics world owning every body and constraint in it.
class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsSettings& settings = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// A box with the given half sizes.
  BodyId createBox(const BodyDef& def, const Vec3& half_extents);
  /// A sphere.
  BodyId createSphere(const BodyDef& def, double radius);
  /// The convex hull of `points` (body frame, around the centre of mass).
  BodyId createConvexHull(const BodyDef& def, const std::vector<Vec3>& points);
  /// Static terrain from a heightfield centred on the origin.
  BodyId createHeightfield(const Heightfield& field, double friction);
  /// Makes a static body's friction vary over the ground: every new contact with it takes
  /// `friction(x, y)` at its point, times the other body's friction (Bullet's product rule).
  void setGroundFriction(BodyId id, std::function<double(double x, double y)> friction);
  /// Gives the listed children of a compound body (bit i: child i, for i < 31) no friction at
  /// all; Bullet has no per-child friction, so this is set on every new contact point.
  void setFrictionlessChildren(BodyId id, uint32_t child_mask);
  /// Removes a body and everything constrained to it; the id becomes stale.
  void destroyBody(BodyId id);
  /// Whether the id names a live body.
  bool exists(BodyId id) const;

  /// Pose of a body's centre of mass.
  Pose pose(BodyId id) const;
  /// Linear velocity (m/s).
  Vec3 linearVelocity(BodyId id) const;
  /// Angular velocity (rad/s).
  Vec3 angularVelocity(BodyId id) const;
  /// Moves a body and sets its velocities, waking it and dropping its stale contacts.
  void teleport(BodyId id, const Pose& pose, const Vec3& linear_velocity,
                const Vec3& angular_velocity);
  /// Sets a body's linear velocity (also to non-finite values, to test the stability guard).
  void setLinearVelocity(BodyId id, const Vec3& velocity);

  /// Advances exactly one step of `dt` seconds.
  void step(double dt);
  /// First hit along a segment against the groups in `mask`.
  RayHit rayCast(const Vec3& from, const Vec3& to, int mask = kGroupAll) const;

  /// Every contact of the last step with a total normal impulse of at least `min_impulse`.
  std::vector<ContactImpulse> contactImpulses(double min_impulse) const;
  /// Live bodies whose shape overlaps a box at `pose` with the given half sizes.
  std::vector<BodyId> overlapBox(const Pose& pose, const Vec3& half_extents, int mask) const;
  /// Ties two anchors (in their bodies' frames) so they stay at most `length` apart.
  RopeId createRope(BodyId a, const Vec3& anchor_a, BodyId b, const Vec3& anchor_b, double length);
  /// Removes a rope; the id becomes invalid.
  void destroyRope(RopeId id);
  /// A live rope's state.
  RopeState ropeState(RopeId id) const;
  /// Carried bodies are kinematic and collide with nothing; released ones are dynamic again.
  void setCarried(BodyId id, bool carried);
  /// Mass of a body (kg; zero for static ones).
  double mass(BodyId id) const;

  /// FNV-1a over every body's transform and velocities in creation order.
  uint64_t stateHash() const;
  /// Bodies whose transform or velocity is non-finite or beyond the limits.
  std::vector<BodyId> unstableBodies(double max_linear_speed, double max_angular_speed) const;
  /// Number of live bodies, static ones included.
  int bodyCount() const;
  /// Number of dynamic bodies that are awake.
  int awakeBodyCount() const;
  /// Appends a snapshot of every live body of the given roles.
  void appendSnapshots(std::vector<BodySnapshot>& out, std::initializer_list<BodyRole> roles) const;

  struct Impl;
  /// Bullet-level access for src/physics and the vehicle rig only (src/physics/bullet_world.h).
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
