// A small fixed world for the renderer tests: hills that are not symmetric, and bodies of every
// shape placed unevenly around the vehicle so that every camera sees something different.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/shape.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/render/gl_context.h"

namespace rcvsim::test {

/// One headless context for the whole test binary: creating EGL displays repeatedly is slow.
/// Every renderer of the tests is made and used while it is current.
inline GlContext& headlessContext() {
  static std::unique_ptr<GlContext> ctx = [] {
    auto c = createHeadlessContext();
    if (!c) ADD_FAILURE() << c.describeErrors();
    return c ? std::move(c.value()) : nullptr;
  }();
  return *ctx;
}

inline Heightfield testTerrain() {
  Heightfield hf;
  hf.columns = 97;
  hf.rows = 97;
  hf.spacing = 0.5;
  for (int r = 0; r < hf.rows; ++r)
    for (int c = 0; c < hf.columns; ++c) {
      const double x = hf.minX() + c * hf.spacing, y = hf.minY() + r * hf.spacing;
      const double yard = std::min(1.0, std::hypot(x, y) / 8.0);
      hf.heights.push_back(yard * (1.2 * std::sin(x / 4.0) * std::cos(y / 6.0) + 0.04 * x + 0.5));
    }
  return hf;
}

struct TestScene {
  SceneModel model;  ///< the shapes and models the snapshot's bodies name
  SimSnapshot snapshot;

  /// Registers a shape; its id.
  ShapeId addShape(ShapeInfo shape) {
    model.shapes.push_back(std::move(shape));
    return ShapeId{uint32_t(model.shapes.size() - 1)};
  }
  /// Registers a model file; its id.
  MeshId addMesh(std::string path) {
    model.meshes.push_back(std::move(path));
    return MeshId{uint32_t(model.meshes.size() - 1)};
  }
  /// Places a body of a new shape.
  BodySnapshot& add(BodyRole role, ShapeInfo shape, Vec3 position, double yaw) {
    return place(role, addShape(std::move(shape)), position, yaw);
  }
  /// Places a body of a registered shape; bodies are numbered from 1 in the order placed.
  BodySnapshot& place(BodyRole role, ShapeId shape, Vec3 position, double yaw) {
    BodySnapshot b;
    b.shape = shape;
    b.id = BodyId{uint32_t(snapshot.bodies.size() + 1)};
    b.role = role;
    b.pose.position = position;
    b.pose.orientation = yawRotation(yaw);
    snapshot.bodies.push_back(b);
    return snapshot.bodies.back();
  }
};

inline std::unique_ptr<TestScene> testScene() {
  auto scene = std::make_unique<TestScene>();
  SimSnapshot& s = scene->snapshot;
  s.time = 83.4;
  s.vehicle.chassis.position = {0.0, 0.0, 0.5};
  s.vehicle.chassis.orientation = yawRotation(0.35);
  s.vehicle.ground_speed = 1.25;
  s.vehicle.left_track_speed = 1.3;
  s.vehicle.right_track_speed = 1.2;
  s.vehicle.handbrake = true;
  auto box = [](Vec3 half) {
    ShapeInfo i;
    i.kind = ShapeKind::Box;
    i.half_extents = half;
    return i;
  };
  ShapeInfo ball;
  ball.kind = ShapeKind::Sphere;
  ball.radius = 0.8;
  ShapeInfo rock;
  rock.kind = ShapeKind::ConvexHull;
  rock.hull_points = {{0.6, 0, 0}, {-0.5, 0.2, 0},  {0, 0.7, 0.1},     {0.1, -0.6, 0},
                      {0, 0, 0.9}, {0.3, 0.3, 0.5}, {-0.3, -0.3, 0.4}, {0.2, -0.2, -0.2}};
  scene->add(BodyRole::Obstacle, box({2.0, 0.3, 1.0}), {9.0, 4.0, 1.4}, 0.3);     // wall ahead
  scene->add(BodyRole::Obstacle, box({0.5, 0.5, 0.5}), {4.0, 7.0, 1.0}, 0.8);     // front left
  scene->add(BodyRole::Prop, ball, {6.0, -3.0, 1.3}, 0.0);                        // front right
  scene->add(BodyRole::Debris, rock, {-6.0, 4.0, 0.8}, 1.0);                      // rear left
  scene->add(BodyRole::Obstacle, box({0.4, 2.5, 1.5}), {-5.0, -6.0, 1.5}, -0.4);  // rear right
  return scene;
}

}  // namespace rcvsim::test
