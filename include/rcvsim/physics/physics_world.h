// The physics world behind a small handle-based API; Bullet stays inside src/physics. Bodies,
// shapes, joints and ropes are named by ids; a stale id is a programmer error (asserted), except
// where a function says it ignores one.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/ids.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/shape.h"
#include "rcvsim/core/snapshot.h"

namespace rcvsim {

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
  Vec3 anisotropic_friction = Vec3::Ones();  ///< friction scale along the body's own axes
  std::optional<Vec3> inertia_box;  ///< half sizes of a box whose inertia replaces the shape's
  bool allow_sleep = true;          ///< may the body be put to sleep when it rests
  int group = kGroupDynamic;        ///< collision group of the body
  int mask = kGroupAll;             ///< groups it collides with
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

/// One contact point of a body with another, as the solver last saw it.
struct ContactPoint {
  BodyId other;                 ///< the body on the other side
  int child = -1;               ///< the body's compound child at the point, -1 when not compound
  double friction = 0.0;        ///< combined friction the solver used
  double impulse = 0.0;         ///< normal impulse of the last step (N s)
  Vec3 point = Vec3::Zero();    ///< on the body's surface (world)
  Vec3 normal = Vec3::UnitZ();  ///< out of the other body: the way the contact pushes this one
  double distance = 0.0;        ///< between the two surfaces along the normal (m); < 0: overlap
};

/// Handle to a rope (a maximum-distance constraint between two anchors).
struct RopeId {
  uint32_t index = UINT32_MAX;  ///< slot in the world
  /// Whether it names a rope slot.
  bool valid() const { return index != UINT32_MAX; }
};

/// Handle to a hinge joint.
struct JointId {
  uint32_t index = UINT32_MAX;  ///< slot in the world
  /// Whether it names a joint slot.
  bool valid() const { return index != UINT32_MAX; }
};

/// A hinge that lets body b turn about one axis relative to body a.
struct HingeDef {
  BodyId a, b;                     ///< the two bodies
  Vec3 pivot_a = Vec3::Zero();     ///< the pivot in a's frame (m, from its centre of mass)
  Vec3 pivot_b = Vec3::Zero();     ///< the pivot in b's frame
  Vec3 axis_a = Vec3::UnitY();     ///< the hinge axis in a's frame
  Vec3 axis_b = Vec3::UnitY();     ///< the hinge axis in b's frame
  bool collide_connected = false;  ///< whether the two bodies still collide with each other
};

/// Handle to a belt.
struct BeltId {
  uint32_t index = UINT32_MAX;  ///< slot in the world
  /// Whether it names a belt slot.
  bool valid() const { return index != UINT32_MAX; }
};

/// A belt over some compound children of a body: their surface moves round an axle of the
/// body, as a track's belt round its wheels, and drives what they touch (Bullet's contact
/// motion). Where a child touches along normal n (into the body) it drives the body along
/// axle x n; across that, friction is a share of the belt's.
struct BeltDef {
  BodyId body;                          ///< a compound body
  uint32_t child_mask = 0;              ///< its children the belt runs over (bit i: child i < 31)
  Vec3 axle = Vec3::UnitY();            ///< in the body's frame
  double lateral_friction_scale = 1.0;  ///< friction along the axle as a share of the belt's
  double contact_stiffness = 0.0;       ///< of each of its contacts (N/m); 0: rigid
  double contact_damping = 0.0;         ///< of each of its contacts (N s/m), with a stiffness
};

/// A rope's state after a step.
struct RopeState {
  Vec3 anchor_a = Vec3::Zero();  ///< world position of the anchor on body a
  Vec3 anchor_b = Vec3::Zero();  ///< world position of the anchor on body b
  double length = 0;             ///< the rope's length: the anchors' largest allowed distance (m)
  double distance = 0;           ///< the anchors' distance now (m)
  double tension = 0;            ///< the rope's pull in the last step (N); zero while slack
};

/// Solver and world parameters, fixed when the world is created.
struct PhysicsSettings {
  Vec3 gravity = {0.0, 0.0, -9.81};  ///< m/s^2
  int solver_iterations = 10;        ///< sequential-impulse iterations per step
  /// Two friction directions per contact, so anisotropic friction acts across as well as along.
  bool two_friction_directions = false;
  /// A seeded random constraint order each iteration (deterministic; removes order bias).
  bool randomize_constraint_order = false;
  /// rcvsim's faster ground and hull-pair collision algorithms; false: Bullet's, to check them.
  bool custom_collision = true;
};

/// A dynamics world owning every shape, body and constraint in it.
class PhysicsWorld {
 public:
  /// A world with these settings; asserts that they are finite and sensible.
  explicit PhysicsWorld(const PhysicsSettings& settings = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// The settings the world was created with.
  const PhysicsSettings& settings() const;

  /// Registers a shape for any number of bodies; a compound's children must be registered.
  ShapeId addShape(ShapeInfo shape);
  /// Every registered shape, indexed by ShapeId.
  const std::vector<ShapeInfo>& shapes() const;

  /// A body of a registered shape.
  BodyId createBody(const BodyDef& def, ShapeId shape);
  /// A box with the given half sizes (registers its shape).
  BodyId createBox(const BodyDef& def, const Vec3& half_extents);
  /// A sphere (registers its shape).
  BodyId createSphere(const BodyDef& def, double radius);
  /// The convex hull of `points` (body frame, around the centre of mass; registers its shape).
  BodyId createConvexHull(const BodyDef& def, const std::vector<Vec3>& points);
  /// Static terrain from a heightfield centred on the origin.
  BodyId createHeightfield(const Heightfield& field, double friction);
  /// Makes a static body's friction vary over the ground: every new contact with it takes
  /// `friction(x, y)` at its point, times the other body's friction (Bullet's product rule).
  void setGroundFriction(BodyId id, std::function<double(double x, double y)> friction);
  /// Gives the listed children of a compound body (bit i: child i, for i < 31) their own
  /// friction (times the other body's); Bullet has no per-child friction, so this is set on
  /// every new contact point. Zero friction also zeroes their rolling and spinning friction.
  void setChildFriction(BodyId id, uint32_t child_mask, double friction);
  /// Removes a body and everything constrained to it; the id becomes stale. A stale id is
  /// ignored: the stability guard may have removed the body already.
  void destroyBody(BodyId id);
  /// Whether the id names a live body.
  bool exists(BodyId id) const;

  /// Pose of a body's centre of mass.
  Pose pose(BodyId id) const;
  /// A direction in the body's frame, in the world frame.
  Vec3 toWorldDirection(BodyId id, const Vec3& local) const;
  /// Linear velocity (m/s).
  Vec3 linearVelocity(BodyId id) const;
  /// Angular velocity (rad/s).
  Vec3 angularVelocity(BodyId id) const;
  /// Velocity of the body's point at `offset` (world frame) from its centre of mass (m/s).
  Vec3 velocityAt(BodyId id, const Vec3& offset) const;
  /// Moves a body and sets its velocities, waking it and dropping its stale contacts.
  void teleport(BodyId id, const Pose& pose, const Vec3& linear_velocity,
                const Vec3& angular_velocity);
  /// Sets a body's linear velocity (also to non-finite values, to test the stability guard).
  void setLinearVelocity(BodyId id, const Vec3& velocity);
  /// Applies a force for the next step at `offset` (world frame) from the centre of mass.
  void applyForce(BodyId id, const Vec3& force, const Vec3& offset);
  /// Applies a torque for the next step (world frame).
  void applyTorque(BodyId id, const Vec3& torque);

  /// A hinge between two live bodies; the world owns it until either body goes.
  JointId createHinge(const HingeDef& def);
  /// Drives the hinge towards `target_speed` (rad/s, b relative to a, negative about the
  /// axis) with at most `max_impulse` per step (N m s).
  void setHingeMotor(JointId id, double target_speed, double max_impulse);
  /// Limits the hinge angle to [lower, upper] (rad); lower above upper leaves it free.
  void setHingeLimits(JointId id, double lower, double upper);
  /// The hinge's angle now (rad).
  double hingeAngle(JointId id) const;

  /// A belt on a live body; it goes with the body.
  BeltId createBelt(const BeltDef& def);
  /// Drives a belt for the next steps: its surface moves at `speed` (m/s) relative to the body
  /// and pushes with at most `max_force` (N) in all, shared by its contacts' loads.
  void driveBelt(BeltId id, double speed, double max_force);
  /// The normal impulse a belt's contacts took in the last step (N s).
  double beltLoad(BeltId id) const;

  /// Advances exactly one step of `dt` seconds.
  void step(double dt);
  /// First hit along a segment against the groups in `mask`.
  RayHit rayCast(const Vec3& from, const Vec3& to, int mask = kGroupAll) const;

  /// Every contact of the last step with a total normal impulse of at least `min_impulse`.
  std::vector<ContactImpulse> contactImpulses(double min_impulse) const;
  /// For each body, the sum of the normal impulses its contacts pushed it with in the last step
  /// (world, N s; zero where it touches nothing), in one pass over the contacts.
  std::vector<Vec3> normalImpulses(std::span<const BodyId> bodies) const;
  /// Every contact point of a body now.
  std::vector<ContactPoint> contactPoints(BodyId id) const;
  /// Live bodies whose shape overlaps a box at `pose` with the given half sizes.
  std::vector<BodyId> overlapBox(const Pose& pose, const Vec3& half_extents, int mask) const;
  /// Ties two anchors (in their bodies' frames) so they stay at most `length` apart.
  RopeId createRope(BodyId a, const Vec3& anchor_a, BodyId b, const Vec3& anchor_b, double length);
  /// Removes a rope; the id becomes invalid. An invalid or removed rope is ignored.
  void destroyRope(RopeId id);
  /// A rope's state (all zero for an invalid or removed rope).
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
  /// What a body is for.
  BodyRole role(BodyId id) const;
  /// A live body's snapshot (with no mesh).
  BodySnapshot snapshotOf(BodyId id) const;
  /// Appends a snapshot of every live body of the given roles (with no mesh).
  void appendSnapshots(std::vector<BodySnapshot>& out, std::initializer_list<BodyRole> roles) const;

  struct Impl;  ///< Bullet's side, for src/physics only

 private:
  friend Impl& bulletWorld(PhysicsWorld& world);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
