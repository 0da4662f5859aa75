#include "rcvsim/sim/world_bodies.h"

#include <cmath>
#include <random>

namespace rcvsim {

namespace {

// a wedge rising along local +x: run along x, width along y, rise along z, base at z = 0
std::vector<Vec3> wedgePoints(const Vec3& size) {
  const double hx = size.x() / 2, hy = size.y() / 2, h = size.z();
  return {{-hx, -hy, 0}, {hx, -hy, 0}, {-hx, hy, 0}, {hx, hy, 0}, {hx, -hy, h}, {hx, hy, h}};
}

// a rough convex lump: points on an ellipsoid with random radii. std::mt19937_64 and our own
// uniform mapping are used because std::uniform_real_distribution differs between libraries.
std::vector<Vec3> rubblePoints(std::mt19937_64& rng, const Vec3& extent, int count) {
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    const double z = uniform(-1, 1), a = uniform(0, 2 * M_PI), s = std::sqrt(1 - z * z);
    const double scale = uniform(0.7, 1.0);
    points.emplace_back(0.5 * extent.x() * s * std::cos(a) * scale,
                        0.5 * extent.y() * s * std::sin(a) * scale, 0.5 * extent.z() * z * scale);
  }
  return points;
}

}  // namespace

BodyId addObstacle(PhysicsWorld& physics, const ObstacleDef& obstacle) {
  BodyDef def;
  def.role = BodyRole::Obstacle;
  def.friction = obstacle.friction;
  def.group = kGroupStatic;
  def.mask = kGroupAll;  // static pairs are skipped anyway; queries of any group hit it
  def.pose = obstacle.pose;
  if (obstacle.kind == ObstacleKind::Ramp)
    return physics.createConvexHull(def, wedgePoints(obstacle.size));
  def.pose.position.z() += obstacle.size.z() / 2;
  return physics.createBox(def, obstacle.size / 2);
}

std::vector<BodyId> addDebrisField(PhysicsWorld& physics, const DebrisFieldDef& field,
                                   const Heightfield& terrain) {
  std::mt19937_64 rng(field.seed);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<BodyId> bodies;
  // pieces start in the cells of a grid over the disc, taken in a random order, layer upon layer
  // once a layer is full, so none overlap at spawn and a sparse field is spread evenly
  const double cell = field.max_size * field.spacing;
  std::vector<Vec3> slots;
  const int per_side = std::max(1, int(2 * field.radius / cell));
  for (int row = 0; row < per_side; ++row)
    for (int col = 0; col < per_side; ++col) {
      const Vec3 offset(-field.radius + (col + 0.5) * cell, -field.radius + (row + 0.5) * cell, 0);
      if (offset.head<2>().norm() <= field.radius || per_side == 1) slots.push_back(offset);
    }
  for (size_t i = slots.size(); i > 1; --i)
    std::swap(slots[i - 1], slots[size_t(uniform(0, double(i)))]);
  for (int i = 0; i < field.count; ++i) {
    const int layer = i / int(slots.size());
    if (layer >= field.max_layers) break;
    const Vec3 at = field.centre + slots[size_t(i) % slots.size()];
    const double x = at.x(), y = at.y();
    const Vec3 extent(uniform(field.min_size, field.max_size),
                      uniform(field.min_size, field.max_size),
                      uniform(field.min_size, field.max_size));
    BodyDef def;
    def.role = BodyRole::Debris;
    def.mass =
        field.density * extent.prod() * 0.5;  // an ellipsoid-ish lump fills about half its box
    def.friction = 0.7;
    // a little rolling and spinning friction lets a pile come to rest and sleep (otherwise a few
    // rocking pieces keep the whole island awake; measured in rcvsim-bench physics)
    def.rolling_friction = 0.02;
    def.spinning_friction = 0.02;
    def.pose.position = Vec3(x, y, terrain.heightAt(x, y) + 0.5 * cell + layer * cell);
    def.pose.orientation = Quat(Eigen::AngleAxisd(uniform(0, 2 * M_PI), Vec3::UnitZ()));
    bodies.push_back(physics.createConvexHull(def, rubblePoints(rng, extent, field.hull_points)));
  }
  return bodies;
}

WorldBodies buildWorld(PhysicsWorld& physics, const WorldDef& def, const Heightfield& terrain) {
  WorldBodies bodies;
  bodies.terrain = physics.createHeightfield(terrain, def.terrain.friction);
  for (const ObstacleDef& obstacle : def.obstacles) {
    ObstacleDef placed = obstacle;
    placed.pose.position.z() +=
        terrain.heightAt(obstacle.pose.position.x(), obstacle.pose.position.y());
    bodies.obstacles.push_back(addObstacle(physics, placed));
  }
  for (const DebrisFieldDef& field : def.debris) {
    auto pieces = addDebrisField(physics, field, terrain);
    bodies.debris.insert(bodies.debris.end(), pieces.begin(), pieces.end());
  }
  return bodies;
}

std::vector<BodyId> addPlantBodies(PhysicsWorld& physics, const std::vector<Plant>& plants) {
  std::vector<BodyId> bodies;
  for (const Plant& plant : plants) {
    if (!plantCollides(plant.kind)) {
      bodies.emplace_back();
      continue;
    }
    const double s = plant.scale;
    std::vector<Vec3> points;
    double centre_z = 0.0;
    if (plant.kind == PlantKind::Tree) {
      // the trunk (tree.gltf: 0.18 m radius at the foot), sunk a little into the ground; the
      // branches above give way
      constexpr double kRadius = 0.18, kHeight = 3.2, kSink = 0.3;
      centre_z = 0.5 * (kHeight - kSink) * s;
      for (int i = 0; i < 8; ++i) {
        const double a = i * M_PI / 4;
        for (double z : {-kSink, kHeight})
          points.emplace_back(kRadius * s * std::cos(a), kRadius * s * std::sin(a),
                              z * s - centre_z);
      }
    } else {
      // rock.gltf: a lumpy ellipsoid of half sizes 0.55 x 0.45 x 0.4 with its foot buried
      const Vec3 half(0.55, 0.45, 0.40);
      centre_z = 0.28 * s;
      for (double elevation : {-0.35, 0.25, 0.8})
        for (int i = 0; i < 8; ++i) {
          const double a = (i + (elevation > 0 ? 0.5 : 0.0)) * M_PI / 4;
          points.emplace_back(half.x() * s * std::cos(a) * std::cos(elevation),
                              half.y() * s * std::sin(a) * std::cos(elevation),
                              half.z() * s * std::sin(elevation));
        }
      points.emplace_back(0, 0, half.z() * s);
    }
    BodyDef def;
    def.role = BodyRole::Plant;
    def.pose.position = plant.position + Vec3(0, 0, centre_z);
    def.pose.orientation = yawRotation(plant.yaw);
    def.group = kGroupStatic;
    bodies.push_back(physics.createConvexHull(def, points));
  }
  return bodies;
}

}  // namespace rcvsim
