// Bodies built from the world's data: obstacles, debris and the plants that stop the vehicle.
#include <gtest/gtest.h>

#include "rcvsim/sim/world_bodies.h"

namespace rcvsim {
namespace {

TEST(WorldBodies, TreesAndRocksGetCollisionBodiesGrassAndBushesNone) {
  PhysicsWorld physics;
  const std::vector<Plant> plants = {{PlantKind::Tree, {0, 0, 0}, 0.3, 1.0},
                                     {PlantKind::Rock, {5, 0, 0}, 0.0, 1.0},
                                     {PlantKind::Grass, {10, 0, 0}, 0.0, 1.0},
                                     {PlantKind::Bush, {15, 0, 0}, 0.0, 1.0}};
  const std::vector<BodyId> bodies = addPlantBodies(physics, plants);
  ASSERT_EQ(bodies.size(), plants.size());  // indexed like the plants
  EXPECT_TRUE(bodies[0].valid() && bodies[1].valid());
  EXPECT_FALSE(bodies[2].valid() || bodies[3].valid());
  auto hitAt = [&](double x, double z) {
    return physics.rayCast({x - 2, 0, z}, {x + 2, 0, z}, kGroupStatic);
  };
  EXPECT_TRUE(hitAt(0, 1.0).hit);  // the trunk at bumper height
  EXPECT_NEAR(hitAt(0, 1.0).point.x(), -0.18, 0.03);
  EXPECT_TRUE(hitAt(5, 0.3).hit);    // the rock
  EXPECT_FALSE(hitAt(10, 0.2).hit);  // grass
  EXPECT_FALSE(hitAt(15, 0.4).hit);  // bush
}

}  // namespace
}  // namespace rcvsim
