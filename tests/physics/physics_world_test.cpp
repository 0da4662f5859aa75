// PhysicsWorld through its handle API: shapes registered once, bodies and their ids, hinges and
// their motors, per-child friction, contact queries, snapshots, and checked stale ids.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "flat_ground.h"
#include "rcvsim/core/assert.h"
#include "rcvsim/physics/physics_world.h"

namespace rcvsim {
namespace {

constexpr double kDt = 1.0 / 240;

BodyDef dynamicAt(const Vec3& position, double mass = 10) {
  BodyDef def;
  def.mass = mass;
  def.pose.position = position;
  return def;
}

void run(PhysicsWorld& physics, double seconds) {
  for (int i = 0; i < int(seconds / kDt); ++i) physics.step(kDt);
}

TEST(PhysicsWorld, RayHitsTheHeightfieldWhereItsHeightSays) {
  Heightfield field = test::flatGround(65, 65, 0.5);
  for (int r = 0; r < field.rows; ++r)
    for (int c = 0; c < field.columns; ++c)
      field.heights[size_t(r) * field.columns + c] = 0.05 * c + 0.5 * std::sin(0.3 * r);
  PhysicsWorld physics;
  physics.createHeightfield(field, 0.8);
  for (double x : {-14.0, 3.3, 11.0}) {
    const RayHit hit = physics.rayCast(Vec3(x, 3, 50), Vec3(x, 3, -50));
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.point.z(), field.heightAt(x, 3), 0.05) << x;
  }
}

TEST(PhysicsWorld, AShapeIsRegisteredOnceAndServesManyBodies) {
  PhysicsWorld physics;
  const ShapeId box = physics.addShape(boxShape(Vec3(0.5, 0.5, 0.5)));
  const BodyId a = physics.createBody(dynamicAt({0, 0, 5}), box);
  const BodyId b = physics.createBody(dynamicAt({3, 0, 5}), box);
  EXPECT_EQ(physics.shapes().size(), 1u);
  std::vector<BodySnapshot> snaps;
  physics.appendSnapshots(snaps, {BodyRole::Obstacle});
  ASSERT_EQ(snaps.size(), 2u);
  EXPECT_EQ(snaps[0].id, a);
  EXPECT_EQ(snaps[1].id, b);
  EXPECT_EQ(snaps[0].shape, box);
  EXPECT_EQ(snaps[1].shape, box);
  EXPECT_FALSE(snaps[0].mesh.valid());
  // a convenience creator registers its own shape
  physics.createSphere(dynamicAt({6, 0, 5}), 0.3);
  EXPECT_EQ(physics.shapes().size(), 2u);
  EXPECT_EQ(physics.shapes()[1].kind, ShapeKind::Sphere);
}

TEST(PhysicsWorld, AReusedSlotGetsANewGenerationSoTheOldIdIsStale) {
  PhysicsWorld physics;
  const BodyId first = physics.createBox(dynamicAt({0, 0, 1}), Vec3::Constant(0.5));
  physics.destroyBody(first);
  EXPECT_FALSE(physics.exists(first));
  physics.destroyBody(first);  // a stale id is ignored here: the guard may have got there first
  const BodyId second = physics.createBox(dynamicAt({0, 0, 1}), Vec3::Constant(0.5));
  EXPECT_EQ(second.index, first.index);
  EXPECT_NE(second.generation, first.generation);
  EXPECT_TRUE(physics.exists(second));
  EXPECT_FALSE(physics.exists(first));
  EXPECT_EQ(physics.bodyCount(), 1);
}

// the checks exist in debug and sanitizer builds (CI runs both); a release build has none
#ifdef RCVSIM_ENABLE_ASSERTS
std::string g_failed;
struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};
void throwOnFailure(const char*, const char* message, const char*, int) {
  g_failed = message;
  throw CheckFailed(message);
}

TEST(PhysicsWorld, AStaleIdIsAProgrammerErrorNotAZeroPose) {
  const AssertHandler previous = setAssertHandler(throwOnFailure);
  PhysicsWorld physics;
  const BodyId body = physics.createBox(dynamicAt({0, 0, 1}), Vec3::Constant(0.5));
  physics.destroyBody(body);
  EXPECT_THROW((void)physics.pose(body), CheckFailed);
  EXPECT_NE(g_failed.find("stale"), std::string::npos);
  EXPECT_THROW((void)physics.linearVelocity(BodyId{}), CheckFailed);
  EXPECT_THROW(physics.createBody(dynamicAt({0, 0, 1}), ShapeId{42}), CheckFailed);
  BodyDef bad = dynamicAt({std::nan(""), 0, 0});
  EXPECT_THROW(physics.createBox(bad, Vec3::Ones()), CheckFailed);
  setAssertHandler(previous);
}

#endif  // RCVSIM_ENABLE_ASSERTS

TEST(PhysicsWorld, SettingsAreTheWorldsFromTheStart) {
  PhysicsSettings settings;
  settings.gravity = {0, 0, -3.7};  // Mars
  settings.solver_iterations = 7;
  settings.two_friction_directions = true;
  PhysicsWorld physics(settings);
  EXPECT_EQ(physics.settings().solver_iterations, 7);
  EXPECT_TRUE(physics.settings().two_friction_directions);
  const BodyId ball = physics.createSphere(dynamicAt({0, 0, 10}), 0.2);
  run(physics, 1.0);
  EXPECT_NEAR(physics.linearVelocity(ball).z(), -3.7, 0.05);
}

TEST(PhysicsWorld, AHingeMotorSpinsTheWheelAboutItsAxleOnly) {
  PhysicsSettings settings;
  settings.gravity = Vec3::Zero();
  PhysicsWorld physics(settings);
  const BodyId hub = physics.createBox(dynamicAt({0, 0, 0}, 100), Vec3::Constant(0.3));
  const BodyId wheel = physics.createSphere(dynamicAt({0, 1, 0}, 5), 0.2);
  HingeDef hinge;
  hinge.a = hub;
  hinge.b = wheel;
  hinge.pivot_a = {0, 1, 0};
  const JointId joint = physics.createHinge(hinge);
  for (int i = 0; i < 240; ++i) {
    physics.setHingeMotor(joint, -3.0, 50.0 * kDt);
    physics.step(kDt);
  }
  const Vec3 relative = physics.angularVelocity(wheel) - physics.angularVelocity(hub);
  EXPECT_NEAR(relative.y(), 3.0, 0.1);  // b relative to a, negated about the axis
  EXPECT_NEAR(relative.x(), 0.0, 1e-3);
  EXPECT_NEAR((physics.pose(wheel).position - physics.pose(hub).position).norm(), 1.0, 1e-3);
  // a limit at the current angle locks it
  const double angle = physics.hingeAngle(joint);
  physics.setHingeLimits(joint, angle, angle);
  physics.setHingeMotor(joint, 0.0, 0.0);
  run(physics, 0.5);
  EXPECT_NEAR(physics.hingeAngle(joint), angle, 0.02);
}

std::vector<Vec3> cubePoints(double half) {
  std::vector<Vec3> points;
  for (double x : {-half, half})
    for (double y : {-half, half})
      for (double z : {-half, half}) points.push_back({x, y, z});
  return points;
}

// A rock smaller than two ground cells meets the ground with its corners
// (heightfield_collision.cpp): dropped, it comes to rest on them at its own height above the
// ground, upright, where a ground without those contacts would let it fall through.
TEST(PhysicsWorld, ASmallHullRestsOnTheGroundOnItsCorners) {
  PhysicsWorld physics;
  physics.createHeightfield(test::flatGround(41, 41, 0.5), 0.8);
  const std::vector<Vec3> cube = cubePoints(0.15);
  BodyDef def = dynamicAt({0.1, 0.2, 0.6}, 20);
  def.pose.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const BodyId rock = physics.createConvexHull(def, cube);
  run(physics, 2.0);
  const Pose rest = physics.pose(rock);
  // Bullet's hull surface lies its margin (a tenth of its size here) outside its points
  EXPECT_NEAR(rest.position.z(), 0.15 + 0.03, 0.003);
  EXPECT_LT(physics.linearVelocity(rock).norm(), 1e-3);
  EXPECT_NEAR((rest.orientation * Vec3::UnitZ()).z(), 1.0, 1e-3);
  EXPECT_GE(physics.contactPoints(rock).size(), 3u);
}

// Over a ridge the corners are not enough: a plate laid across one folds of 40 degrees (two 20
// degree slopes) rests on the ridge, as Bullet's GJK on each triangle has it, instead of sinking
// until its corners reach the slopes (15 cm lower).
TEST(PhysicsWorld, APlateAcrossARidgeRestsOnTheRidge) {
  PhysicsWorld physics;
  Heightfield tent = test::flatGround(41, 41, 0.5);
  for (int row = 0; row < tent.rows; ++row)
    for (int column = 0; column < tent.columns; ++column)
      tent.heights[size_t(row * tent.columns + column)] =
          -std::abs(tent.minX() + column * tent.spacing) * std::tan(20 * M_PI / 180);
  physics.createHeightfield(tent, 0.8);
  std::vector<Vec3> plate;
  for (double x : {-0.4, 0.4})
    for (double y : {-0.4, 0.4})
      for (double z : {-0.025, 0.025}) plate.push_back({x, y, z});
  const BodyId body = physics.createConvexHull(dynamicAt({0, 0.1, 0.2}, 20), plate);
  run(physics, 2.0);
  const double ridge = *std::max_element(tent.heights.begin(), tent.heights.end());
  EXPECT_GT(physics.pose(body).position.z(), ridge + 0.02) << "the ridge went into the plate";
}

// Two hulls apart are skipped until they could have closed their gap (hull_collision.cpp): a
// spinning one whose corners sweep past its faces must still hit its neighbour, where a bound
// on its centre's travel alone would let the corner through.
TEST(PhysicsWorld, AHullThatOnlyTurnsStillHitsItsNeighbour) {
  PhysicsSettings settings;
  settings.gravity = Vec3::Zero();
  PhysicsWorld physics(settings);
  BodyDef spinner = dynamicAt({0, 0, 0}, 20);
  spinner.allow_sleep = false;
  const BodyId a = physics.createConvexHull(spinner, cubePoints(0.15));
  // 5 cm clear of its faces, inside the 0.21 m its corners reach
  const BodyId b =
      physics.createConvexHull(dynamicAt({0.15 + 0.05 + 0.15 + 0.06, 0, 0}, 20), cubePoints(0.15));
  run(physics, 0.1);  // measured apart first
  physics.teleport(a, physics.pose(a), Vec3::Zero(), Vec3(0, 0, 6.0));
  run(physics, 0.5);
  EXPECT_GT(physics.linearVelocity(b).norm(), 0.05) << "the corner went through";
}

// Two hulls at rest on each other keep their contacts, moved with them, until they move a
// millimetre against each other: a stack of two rocks stands, the upper neither sinking into the
// lower nor rising off it, and a push still topples it.
TEST(PhysicsWorld, AStackOfTwoHullsStandsAndStillFallsWhenPushed) {
  PhysicsWorld physics;
  physics.createHeightfield(test::flatGround(41, 41, 0.5), 0.8);
  const BodyId lower = physics.createConvexHull(dynamicAt({0, 0, 0.2}, 20), cubePoints(0.15));
  BodyDef upper_def = dynamicAt({0.05, 0, 0.55}, 10);
  upper_def.allow_sleep = false;
  const BodyId upper = physics.createConvexHull(upper_def, cubePoints(0.15));
  run(physics, 2.0);
  const double settled = physics.pose(upper).position.z() - physics.pose(lower).position.z();
  run(physics, 5.0);
  const double later = physics.pose(upper).position.z() - physics.pose(lower).position.z();
  EXPECT_NEAR(later, settled, 0.001);
  EXPECT_NEAR(settled, 0.3 + 2 * 0.03, 0.005) << "the two faces their margins apart";
  for (int i = 0; i < 120; ++i) {
    physics.applyForce(upper, Vec3(200, 0, 0), Vec3::Zero());
    physics.step(kDt);
  }
  run(physics, 2.0);
  EXPECT_LT(physics.pose(upper).position.z(), 0.3) << "it should have been pushed off";
}

// and one that comes straight on meets the other with no more overlap than a plain step gives
TEST(PhysicsWorld, AHullComingStraightOnMeetsItsNeighbour) {
  PhysicsSettings settings;
  settings.gravity = Vec3::Zero();
  PhysicsWorld physics(settings);
  const BodyId a = physics.createConvexHull(dynamicAt({0, 0, 0}, 20), cubePoints(0.15));
  const BodyId b = physics.createConvexHull(dynamicAt({1.0, 0, 0}, 20), cubePoints(0.15));
  run(physics, 0.1);
  physics.setLinearVelocity(a, Vec3(2, 0, 0));
  double closest = 1;
  for (int i = 0; i < 240; ++i) {
    physics.step(kDt);
    closest = std::min(closest, physics.pose(b).position.x() - physics.pose(a).position.x());
  }
  EXPECT_GT(physics.linearVelocity(b).x(), 0.5) << "never met";
  EXPECT_GT(closest, 0.3 - 0.01) << "overlapped by more than a step's travel";
}

// a 1000 kg cart: a box (child 0) on four spheres (children 1 to 4) that a belt runs over,
// resting on ground of friction 0.8 (the contacts' friction is 0.64: Bullet's product)
struct Cart {
  BodyId body;
  BeltId belt;
};

PhysicsSettings beltSettings() {
  PhysicsSettings settings;
  settings.two_friction_directions = true;
  return settings;
}

Cart beltedCart(PhysicsWorld& physics, double lateral_friction_scale) {
  physics.createHeightfield(test::flatGround(81, 41, 0.5), 0.8);
  ShapeInfo compound = compoundShape(Vec3(1, 1, 0.5));
  Pose box;
  box.position = {0, 0, 0.2};
  compound.children.push_back({physics.addShape(boxShape(Vec3(0.8, 0.5, 0.1))), box});
  for (double x : {-0.6, 0.6})
    for (double y : {-0.4, 0.4}) {
      Pose wheel;
      wheel.position = {x, y, 0};
      compound.children.push_back({physics.addShape(sphereShape(0.1)), wheel});
    }
  const BodyId body = physics.createBody(dynamicAt({0, 0, 0.1}, 1000), physics.addShape(compound));
  BeltDef belt;
  belt.body = body;
  belt.child_mask = 0b11110;
  belt.lateral_friction_scale = lateral_friction_scale;
  return {body, physics.createBelt(belt)};
}

TEST(PhysicsWorld, ABeltDrivesItsBodyAtItsSpeedAndCarriesItsWeight) {
  PhysicsWorld physics(beltSettings());
  const Cart cart = beltedCart(physics, 1.0);
  physics.driveBelt(cart.belt, 1.2, 20000);
  run(physics, 2.0);
  EXPECT_NEAR(physics.linearVelocity(cart.body).x(), 1.2, 0.01);
  EXPECT_NEAR(physics.linearVelocity(cart.body).y(), 0.0, 0.01);
  EXPECT_NEAR(physics.beltLoad(cart.belt), 1000 * 9.81 * kDt, 0.05 * 1000 * 9.81 * kDt);
  // backwards, and held still at zero speed
  physics.driveBelt(cart.belt, -0.5, 20000);
  run(physics, 1.0);
  EXPECT_NEAR(physics.linearVelocity(cart.body).x(), -0.5, 0.01);
  physics.driveBelt(cart.belt, 0.0, 20000);
  run(physics, 1.0);
  const double x = physics.pose(cart.body).position.x();
  run(physics, 1.0);
  EXPECT_NEAR(physics.pose(cart.body).position.x(), x, 1e-4);
}

TEST(PhysicsWorld, ABeltPushesWithNoMoreThanItsForce) {
  // 2 kN on 1000 kg: 2 m/s^2, well under the 6.3 m/s^2 the ground's friction would allow
  PhysicsWorld physics(beltSettings());
  const Cart cart = beltedCart(physics, 1.0);
  run(physics, 0.5);
  physics.driveBelt(cart.belt, 10.0, 2000);
  run(physics, 1.0);
  EXPECT_NEAR(physics.linearVelocity(cart.body).x(), 2.0, 0.15);
}

TEST(PhysicsWorld, ABeltGripsSidewaysWithItsShareOfTheFriction) {
  // pushed sideways with 0.3 of its weight: a share of 0.6 grips (0.38), 0.3 slides (0.19)
  for (double scale : {0.6, 0.3}) {
    PhysicsWorld physics(beltSettings());
    const Cart cart = beltedCart(physics, scale);
    physics.driveBelt(cart.belt, 0.0, 20000);
    run(physics, 0.5);
    for (int i = 0; i < 240; ++i) {
      physics.applyForce(cart.body, Vec3(0, 0.3 * 1000 * 9.81, 0), Vec3::Zero());
      physics.step(kDt);
    }
    const double slid = std::abs(physics.pose(cart.body).position.y());
    if (scale > 0.5)
      EXPECT_LT(slid, 0.005) << "share " << scale;
    else
      EXPECT_GT(slid, 0.5) << "share " << scale;
  }
}

// a compound of a plain box (child 0) and a slide under it (child 1) resting on the ground
BodyId sled(PhysicsWorld& physics) {
  ShapeInfo compound = compoundShape(Vec3(1, 1, 0.3));
  Pose top, bottom;
  top.position = {0, 0, 0.2};
  bottom.position = {0, 0, -0.1};
  compound.children = {{physics.addShape(boxShape(Vec3(0.5, 0.5, 0.1))), top},
                       {physics.addShape(boxShape(Vec3(1.0, 1.0, 0.1))), bottom}};
  return physics.createBody(dynamicAt({0, 0, 0.21}, 200), physics.addShape(compound));
}

TEST(PhysicsWorld, AChildWithItsOwnFrictionSlidesWhereTheRestWouldGrip) {
  for (double friction : {0.0, 0.8}) {
    PhysicsWorld physics;
    physics.createHeightfield(test::flatGround(41, 41, 0.5), 0.8);
    const BodyId body = sled(physics);
    physics.setChildFriction(body, 1u << 1, friction);
    run(physics, 0.3);
    const std::vector<ContactPoint> points = physics.contactPoints(body);
    ASSERT_FALSE(points.empty());
    for (const ContactPoint& p : points) {
      EXPECT_EQ(p.child, 1);
      EXPECT_NEAR(p.friction, friction * 0.8, 1e-12);
    }
    physics.setLinearVelocity(body, {2, 0, 0});
    run(physics, 1.0);
    const double slid = physics.pose(body).position.x();
    if (friction == 0)
      EXPECT_GT(slid, 1.8) << "a frictionless slide keeps its speed";
    else
      EXPECT_LT(slid, 0.5) << "a gripping one stops";
  }
}

TEST(PhysicsWorld, NormalImpulsesGiveTheLoadEachBodyRestsWith) {
  PhysicsWorld physics;
  physics.createHeightfield(test::flatGround(41, 41, 0.5), 0.8);
  const BodyId resting = physics.createSphere(dynamicAt({0, 0, 0.2}), 0.2);
  const BodyId flying = physics.createSphere(dynamicAt({3, 0, 5}), 0.2);
  run(physics, 0.5);
  const std::vector<BodyId> bodies = {resting, flying};
  const std::vector<Vec3> impulses = physics.normalImpulses(bodies);
  // at rest, the ground pushes the sphere up with its weight each step
  EXPECT_NEAR(impulses[0].z(), 10 * 9.81 * kDt, 0.05 * 10 * 9.81 * kDt);
  EXPECT_NEAR(impulses[0].head<2>().norm(), 0.0, 1e-6);
  EXPECT_TRUE(impulses[1].isZero());
}

TEST(PhysicsWorld, ForcesAndVelocitiesAtAPointFollowTheBodysFrame) {
  PhysicsSettings settings;
  settings.gravity = Vec3::Zero();
  PhysicsWorld physics(settings);
  BodyDef def = dynamicAt({0, 0, 0}, 1);
  def.pose.orientation = yawRotation(M_PI / 2);  // local x points along world y
  const BodyId body = physics.createBox(def, Vec3::Constant(0.5));
  EXPECT_TRUE(physics.toWorldDirection(body, Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
  physics.teleport(body, def.pose, Vec3::Zero(), Vec3(0, 0, 2));
  EXPECT_TRUE(physics.velocityAt(body, Vec3(1, 0, 0)).isApprox(Vec3(0, 2, 0), 1e-12));
  physics.teleport(body, def.pose, Vec3::Zero(), Vec3::Zero());
  physics.applyForce(body, Vec3(240, 0, 0), Vec3::Zero());
  physics.step(kDt);
  EXPECT_NEAR(physics.linearVelocity(body).x(), 1.0, 1e-9);  // F dt / m
  physics.applyTorque(body, Vec3(0, 0, 24));
  physics.step(kDt);
  EXPECT_GT(physics.angularVelocity(body).z(), 0.0);
}

TEST(PhysicsWorld, ACarriedBodyCollidesWithNothingAndFallsAgainWhenReleased) {
  PhysicsWorld physics;
  physics.createHeightfield(test::flatGround(41, 41, 0.5), 0.8);
  const BodyId crate = physics.createBox(dynamicAt({0, 0, 2}, 50), Vec3::Constant(0.3));
  physics.setCarried(crate, true);
  EXPECT_EQ(physics.mass(crate), 0.0);
  run(physics, 0.5);
  EXPECT_NEAR(physics.pose(crate).position.z(), 2.0, 1e-9);  // kinematic: it stays put
  physics.setCarried(crate, false);
  EXPECT_EQ(physics.mass(crate), 50.0);
  run(physics, 1.5);
  EXPECT_NEAR(physics.pose(crate).position.z(), 0.3, 0.05);
}

TEST(PhysicsWorld, UnstableBodiesAreFoundAndTheHashFollowsTheState) {
  PhysicsWorld physics;
  const BodyId body = physics.createBox(dynamicAt({0, 0, 1}), Vec3::Constant(0.5));
  const uint64_t before = physics.stateHash();
  EXPECT_TRUE(physics.unstableBodies(60, 150).empty());
  physics.setLinearVelocity(body, Vec3(std::nan(""), 0, 0));
  EXPECT_NE(physics.stateHash(), before);
  ASSERT_EQ(physics.unstableBodies(60, 150).size(), 1u);
  EXPECT_EQ(physics.unstableBodies(60, 150)[0], body);
}

}  // namespace
}  // namespace rcvsim
