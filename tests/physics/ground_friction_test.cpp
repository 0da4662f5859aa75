// PhysicsWorld::setGroundFriction: the ground's friction by position, on each new contact.
#include <gtest/gtest.h>

#include "flat_ground.h"
#include "rcvsim/physics/physics_world.h"

namespace rcvsim {
namespace {

// how far a flat 2 x 2 x 0.2 m slab (it cannot tip) launched along +x at 3 m/s slides on
// ground of friction 0.8, or of the field's friction when one is given
double slide(const std::function<double(double, double)>& field) {
  PhysicsWorld physics;
  const BodyId ground = physics.createHeightfield(test::flatGround(81, 81, 0.5), 0.8);
  if (field) physics.setGroundFriction(ground, field);
  BodyDef def;
  def.mass = 100;
  def.friction = 1.0;
  def.pose.position = {1.0, 0.0, 0.1};
  def.linear_velocity = {3.0, 0.0, 0.0};
  const BodyId box = physics.createBox(def, {1.0, 1.0, 0.1});
  for (int i = 0; i < 240 * 4; ++i) physics.step(1.0 / 240);
  return physics.pose(box).position.x() - 1.0;
}

TEST(GroundFriction, AFieldSetsTheFrictionWhereTheContactIs) {
  // v^2 / (2 mu g): 0.57 m at mu 0.8, 2.3 m at mu 0.2
  const double plain = slide({});
  const double slippery = slide([](double x, double) { return x > 0 ? 0.2 : 0.8; });
  const double same = slide([](double, double) { return 0.8; });
  EXPECT_NEAR(plain, 9.0 / (2 * 0.8 * 9.81), 0.1);
  // a quarter of the friction, about four times the distance (Bullet's contact settling
  // takes a little off)
  EXPECT_GT(slippery, 3.0 * plain);
  EXPECT_LT(slippery, 4.5 * plain);
  EXPECT_NEAR(same, plain, 1e-9);
}

}  // namespace
}  // namespace rcvsim
