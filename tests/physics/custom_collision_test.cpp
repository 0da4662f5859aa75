// rcvsim's own collision algorithms (src/physics/heightfield_collision.h, hull_collision.h)
// against Bullet's, which a world with PhysicsSettings::custom_collision false uses: the deepest
// contact of 300 seeded poses of each pair within 1 mm and 1 degree of Bullet's, but where a
// stated rule says they may differ, and the fold bound of the hulls that meet the ground with
// their corners. Each test prints what it compared, excluded and found at worst.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "rcvsim/physics/physics_world.h"

namespace rcvsim {
namespace {

constexpr double kDt = 1.0 / 240;
constexpr double kDepthTolerance = 0.001;        // m
constexpr double kNormalTolerance = M_PI / 180;  // 1 degree
constexpr int kPoses = 300;
constexpr double kRadToDeg = 180 / M_PI;

// Ground that rolls gently over x < 0 (slopes to 3 degrees, no two triangles within 2 m more
// than a degree apart, where small hulls meet it with their corners) and is bumpy over x > 0
// (slopes to 10 degrees, neighbouring cells 3 degrees apart, where they take GJK on each
// triangle as Bullet does).
Heightfield rollingGround() {
  Heightfield field;
  field.columns = 41;
  field.rows = 41;
  field.spacing = 0.5;
  field.heights.resize(size_t(field.columns) * field.rows);
  for (int r = 0; r < field.rows; ++r)
    for (int c = 0; c < field.columns; ++c) {
      const double x = field.minX() + c * field.spacing, y = field.minY() + r * field.spacing;
      const double bumps = x > 0 ? 0.12 * std::sin(0.9 * x) * std::sin(0.7 * y) : 0.0;
      field.heights[size_t(r) * field.columns + c] =
          0.3 * std::sin(0.15 * x) * std::cos(0.12 * y) + bumps;
    }
  return field;
}

struct Plane {
  Vec3 point, normal;  ///< a point on it and its upward normal
};

// the plane of the ground's triangle under (x, y), as Bullet splits each cell: along the
// diagonal from its corner at (column + 1, row) to the one at (column, row + 1)
Plane groundUnder(const Heightfield& field, double x, double y) {
  const double u = (x - field.minX()) / field.spacing, v = (y - field.minY()) / field.spacing;
  const int c = std::clamp(int(u), 0, field.columns - 2);
  const int r = std::clamp(int(v), 0, field.rows - 2);
  auto corner = [&](int dc, int dr) {
    return Vec3(field.minX() + (c + dc) * field.spacing, field.minY() + (r + dr) * field.spacing,
                field.at(c + dc, r + dr));
  };
  const Vec3 apex = (u - c) + (v - r) <= 1 ? corner(0, 0) : corner(1, 1);
  Vec3 normal = (corner(1, 0) - apex).cross(corner(0, 1) - apex).normalized();
  if (normal.z() < 0) normal = -normal;
  return {apex, normal};
}

double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

struct Deepest {
  bool found = false;
  double distance = 0;          ///< m; negative: overlap
  Vec3 normal = Vec3::UnitZ();  ///< the way the contact pushes the body asked about
  Vec3 point = Vec3::Zero();    ///< on that body
};

Deepest deepestContact(const PhysicsWorld& world, BodyId body) {
  Deepest deepest;
  for (const ContactPoint& p : world.contactPoints(body))
    if (!deepest.found || p.distance < deepest.distance)
      deepest = {true, p.distance, p.normal, p.point};
  return deepest;
}

bool agree(const Deepest& custom, const Deepest& bullet) {
  return custom.found && bullet.found &&
         std::abs(custom.distance - bullet.distance) <= kDepthTolerance &&
         angleBetween(custom.normal, bullet.normal) <= kNormalTolerance;
}

PhysicsSettings settingsWith(bool custom_collision) {
  PhysicsSettings settings;
  settings.gravity = Vec3::Zero();
  settings.custom_collision = custom_collision;
  return settings;
}

// The same bodies in a world with rcvsim's algorithms and in one with Bullet's. Each pose is set
// by teleporting, which drops the pair's algorithm with its contacts, so nothing of an earlier
// pose (a resting piece's kept contacts, a separated pair's skip) carries over; one step then
// runs the collision detection at the pose before the solver moves anything, and the contacts
// read after it are the ones found there. PhysicsWorld has no query for contacts without a step.
struct TwinWorlds {
  PhysicsWorld custom{settingsWith(true)};
  PhysicsWorld bullet{settingsWith(false)};

  template <typename Make>
  BodyId create(Make make) {
    const BodyId id = make(custom);
    EXPECT_EQ(make(bullet), id);
    return id;
  }
  void place(BodyId id, const Pose& pose) {
    custom.teleport(id, pose, Vec3::Zero(), Vec3::Zero());
    bullet.teleport(id, pose, Vec3::Zero(), Vec3::Zero());
  }
  // the deepest contact of the body in each world
  std::pair<Deepest, Deepest> contactsOf(BodyId id) {
    custom.step(kDt);
    bullet.step(kDt);
    return {deepestContact(custom, id), deepestContact(bullet, id)};
  }
};

BodyDef dynamicBody() {
  BodyDef def;
  def.mass = 10;
  return def;
}

Quat randomOrientation(std::mt19937& random) {
  std::normal_distribution<double> normal;
  return Quat(normal(random), normal(random), normal(random), normal(random)).normalized();
}

// a rock of 14 points on an ellipsoid 0.6 by 0.44 by 0.3 m, each drawn in by up to a fifth
std::vector<Vec3> rockPoints(std::mt19937& random) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> scale(0.8, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < 14; ++i) {
    const Vec3 direction = Vec3(normal(random), normal(random), normal(random)).normalized();
    points.push_back(scale(random) * direction.cwiseProduct(Vec3(0.3, 0.22, 0.15)));
  }
  return points;
}

// the pose at (x, y) that puts the lowest of `points` (turned by `turn`) `depth` under the ground
Pose sunkInto(const Heightfield& field, const std::vector<Vec3>& points, const Quat& turn, double x,
              double y, double depth) {
  Pose pose;
  pose.orientation = turn;
  pose.position = Vec3(x, y, 0);
  double lift = -1e9;
  for (const Vec3& p : points) {
    const Vec3 at = pose.position + turn * p;
    const Plane ground = groundUnder(field, at.x(), at.y());
    lift = std::max(lift, -(at - ground.point).dot(ground.normal) / ground.normal.z());
  }
  pose.position.z() = lift - depth;
  return pose;
}

// the eight corners of a box with these half sizes
std::vector<Vec3> boxCorners(const Vec3& half) {
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(half.cwiseProduct(Vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1)));
  return corners;
}

// what a comparison found: poses compared and excluded, and the worst differences compared
struct Tally {
  int compared = 0, excluded = 0;
  double worst_depth = 0, worst_angle = 0;
  double excluded_depth = 0;  ///< the largest depth difference left out

  void exclude(const Deepest& custom, const Deepest& bullet, int pose) {
    ++excluded;
    ASSERT_TRUE(custom.found && bullet.found) << "pose " << pose;
    excluded_depth = std::max(excluded_depth, std::abs(custom.distance - bullet.distance));
  }

  void compare(const Deepest& custom, const Deepest& bullet, int pose) {
    ++compared;
    ASSERT_TRUE(custom.found && bullet.found) << "pose " << pose;
    worst_depth = std::max(worst_depth, std::abs(custom.distance - bullet.distance));
    worst_angle = std::max(worst_angle, angleBetween(custom.normal, bullet.normal));
    EXPECT_TRUE(agree(custom, bullet))
        << "pose " << pose << ": rcvsim's " << custom.distance << " m along "
        << custom.normal.transpose() << ", Bullet's " << bullet.distance << " m along "
        << bullet.normal.transpose();
  }
  void print(const std::string& pair) const {
    std::cout << pair << ": " << compared << " poses compared, worst depth " << 1000 * worst_depth
              << " mm, normal " << worst_angle * kRadToDeg << " deg; " << excluded
              << " left out, their depths up to " << 1000 * excluded_depth << " mm apart\n";
  }
};

// The wheels: spheres of 0.2 m sunk from 2 mm to 1.1 radii into the ground, so about one pose in
// eleven buries the centre. There the algorithms differ by design: rcvsim's one-sided test pushes
// the centre out along the ground's upward normal, Bullet's two-sided one further down (which
// buried the rig's uphill track on a slope); those poses are checked for that and left out.
TEST(CustomCollision, ASphereMeetsTheGroundAsBulletsDoesButForABuriedCentre) {
  const Heightfield field = rollingGround();
  TwinWorlds worlds;
  worlds.create([&](PhysicsWorld& w) { return w.createHeightfield(field, 0.8); });
  constexpr double kRadius = 0.2;
  const BodyId sphere =
      worlds.create([&](PhysicsWorld& w) { return w.createSphere(dynamicBody(), kRadius); });
  std::mt19937 random(23);
  std::uniform_real_distribution<double> place(-8, 8), depth(0.002, 1.1 * kRadius);
  Tally tally;
  for (int i = 0; i < kPoses; ++i) {
    const double x = place(random), y = place(random);
    const Plane ground = groundUnder(field, x, y);
    // the centre `radius - depth` above the plane of the triangle under it
    const double height = kRadius - depth(random);
    Pose pose;
    pose.position = Vec3(x, y, 0);
    pose.position.z() =
        ground.point.z() +
        (height - (pose.position - ground.point).head<2>().dot(ground.normal.head<2>())) /
            ground.normal.z();
    worlds.place(sphere, pose);
    const auto [custom, bullet] = worlds.contactsOf(sphere);
    if (height < 0) {
      tally.exclude(custom, bullet, i);
      EXPECT_GT(custom.normal.z(), 0) << "pose " << i << ": rcvsim's pushes a buried centre up";
      EXPECT_LT(bullet.normal.z(), 0) << "pose " << i << ": Bullet's pushes it down";
      continue;
    }
    tally.compare(custom, bullet, i);
  }
  tally.print("sphere on the ground");
  EXPECT_GT(tally.excluded, 0) << "no pose tried a buried centre";
  EXPECT_LT(tally.excluded, kPoses / 8);
}

// A box as long and thin as the rig's guards takes Bullet's own per-triangle path over fewer
// triangles, which drops none within reach: the same contacts to the bit.
TEST(CustomCollision, ABoxMeetsTheGroundAsBulletsDoes) {
  const Heightfield field = rollingGround();
  TwinWorlds worlds;
  worlds.create([&](PhysicsWorld& w) { return w.createHeightfield(field, 0.8); });
  const Vec3 half(1.0, 0.15, 0.1);
  const BodyId box =
      worlds.create([&](PhysicsWorld& w) { return w.createBox(dynamicBody(), half); });
  const std::vector<Vec3> corners = boxCorners(half);
  std::mt19937 random(23);
  std::uniform_real_distribution<double> place(-8, 8), depth(0.002, 0.05);
  Tally tally;
  for (int i = 0; i < kPoses; ++i) {
    const Quat turn = randomOrientation(random);
    const double x = place(random), y = place(random);
    worlds.place(box, sunkInto(field, corners, turn, x, y, depth(random)));
    const auto [custom, bullet] = worlds.contactsOf(box);
    tally.compare(custom, bullet, i);
  }
  tally.print("box on the ground");
  EXPECT_EQ(tally.worst_depth, 0.0);
}

// A rock small enough to meet the ground with its corners, sunk 2 to 40 mm (its margin is 20 mm:
// Bullet's GJK below that, its EPA beyond). Left out: poses where Bullet's deepest normal is more
// than a degree off the normal of the triangle under its contact. There GJK met a hull face or
// edge with a triangle's edge or vertex, the ground bulging into the hull between its corners,
// which the corners do not see (by design; no deeper than 6 mm on ground that folds a degree), or
// EPA pushed the hull out over a triangle's edge, where the ground goes on (Bullet's internal
// edges). Those poses are checked for rcvsim's contact being the ground's own, or Bullet's. On
// the bumpy half the ground folds under every rock, which then takes Bullet's path.
TEST(CustomCollision, ARockMeetsTheGroundAsBulletsDoesButAtTheGroundsEdges) {
  const Heightfield field = rollingGround();
  TwinWorlds worlds;
  worlds.create([&](PhysicsWorld& w) { return w.createHeightfield(field, 0.8); });
  std::mt19937 random(23);
  const std::vector<Vec3> points = rockPoints(random);
  constexpr double kMargin = 0.02;
  const BodyId rock = worlds.create([&](PhysicsWorld& w) {
    return w.createBody(dynamicBody(), w.addShape(hullShape(points, kMargin)));
  });
  std::uniform_real_distribution<double> place(-8, 8), depth(0.002, 0.04);
  Tally tally;
  int on_corners = 0;
  for (int i = 0; i < kPoses; ++i) {
    const Quat turn = randomOrientation(random);
    const double x = place(random), y = place(random);
    worlds.place(rock, sunkInto(field, points, turn, x, y, depth(random) - kMargin));
    const auto [custom, bullet] = worlds.contactsOf(rock);
    ASSERT_TRUE(custom.found && bullet.found) << "pose " << i;
    // where rcvsim's corners served, its contacts are not Bullet's to the bit
    on_corners += custom.distance != bullet.distance;
    const Plane bullets_ground = groundUnder(field, bullet.point.x(), bullet.point.y());
    if (angleBetween(bullet.normal, bullets_ground.normal) > kNormalTolerance) {
      tally.exclude(custom, bullet, i);
      const Plane ground = groundUnder(field, custom.point.x(), custom.point.y());
      EXPECT_TRUE(agree(custom, bullet) ||
                  angleBetween(custom.normal, ground.normal) <= kNormalTolerance)
          << "pose " << i;
      continue;
    }
    tally.compare(custom, bullet, i);
  }
  tally.print("rock on the ground");
  std::cout << on_corners << " of " << kPoses << " rocks met the ground with their corners\n";
  EXPECT_GT(on_corners, kPoses / 4) << "the gentle half of the ground is for the corners";
  EXPECT_LT(tally.excluded, kPoses / 10);
}

// Two rocks overlapping by up to 5 cm: rcvsim's pair runs Bullet's GJK and EPA, only farther
// (its lookahead), and a fresh pair skips nothing: the same contacts to the bit.
TEST(CustomCollision, TwoRocksMeetAsBulletsDo) {
  TwinWorlds worlds;
  std::mt19937 random(23);
  const std::vector<Vec3> points_a = rockPoints(random), points_b = rockPoints(random);
  const BodyId a =
      worlds.create([&](PhysicsWorld& w) { return w.createConvexHull(dynamicBody(), points_a); });
  const BodyId b =
      worlds.create([&](PhysicsWorld& w) { return w.createConvexHull(dynamicBody(), points_b); });
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> depth(0.002, 0.05);
  auto farthest = [](const std::vector<Vec3>& points, const Quat& turn, const Vec3& along) {
    Vec3 best = turn * points[0];
    for (const Vec3& p : points)
      if (along.dot(turn * p) > along.dot(best)) best = turn * p;
    return best;
  };
  Tally tally;
  for (int i = 0; i < kPoses; ++i) {
    Pose pose_a, pose_b;
    pose_a.orientation = randomOrientation(random);
    pose_b.orientation = randomOrientation(random);
    // b's corner farthest back along a random direction on the line from a's centre to a's
    // corner farthest along it: inside a, so the two overlap
    const Vec3 towards = Vec3(normal(random), normal(random), normal(random)).normalized();
    const Vec3 corner_a = farthest(points_a, pose_a.orientation, towards);
    const Vec3 inside_a = corner_a - depth(random) * corner_a.normalized();
    pose_b.position = inside_a - farthest(points_b, pose_b.orientation, -towards);
    worlds.place(a, pose_a);
    worlds.place(b, pose_b);
    const auto [custom, bullet] = worlds.contactsOf(b);
    tally.compare(custom, bullet, i);
  }
  tally.print("rock on rock");
  EXPECT_EQ(tally.worst_depth, 0.0);
}

// The fold bound: flat ground with a ridge along y at x = 0 whose sides rise and fall at 0.8
// degrees, so each is within a degree of the flat ground before it but the two are 1.6 degrees
// apart. A slab of a rock across the ridge, 2 mm into it, has its corners 4 mm clear of the ground
// either side: met with its corners, it would float 4 mm clear; the ground folds by more than a
// degree under it, so it takes GJK on each triangle, as Bullet does, and meets the ridge.
TEST(CustomCollision, AHullAcrossARidgeOfTwiceTheFoldBoundTakesGjk) {
  Heightfield field;
  field.columns = 21;
  field.rows = 21;
  field.spacing = 0.5;
  field.heights.assign(size_t(field.columns) * field.rows, 0.0);
  const double ridge = field.spacing * std::tan(0.8 / kRadToDeg);  // 7 mm
  for (int r = 0; r < field.rows; ++r) field.heights[size_t(r) * field.columns + 10] = ridge;
  TwinWorlds worlds;
  worlds.create([&](PhysicsWorld& w) { return w.createHeightfield(field, 0.8); });
  const Vec3 half(0.45, 0.3, 0.1);
  constexpr double kMargin = 0.01;
  const BodyId rock = worlds.create([&](PhysicsWorld& w) {
    return w.createBody(dynamicBody(), w.addShape(hullShape(boxCorners(half), kMargin)));
  });
  Pose pose;
  pose.position = Vec3(0, 0.1, ridge + kMargin - 0.002 + half.z());
  worlds.place(rock, pose);
  const auto [custom, bullet] = worlds.contactsOf(rock);
  ASSERT_TRUE(custom.found && bullet.found);
  EXPECT_NEAR(bullet.distance, -0.002, 1e-4) << "Bullet's meets the ridge";
  EXPECT_EQ(custom.distance, bullet.distance);
  EXPECT_EQ(custom.normal, bullet.normal);
}

}  // namespace
}  // namespace rcvsim
