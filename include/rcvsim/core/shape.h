// Body roles and collision shapes as plain descriptions, registered once and named by ShapeId
// afterwards.
#pragma once

#include <string>
#include <vector>

#include "rcvsim/core/assert.h"
#include "rcvsim/core/ids.h"
#include "rcvsim/core/math.h"

namespace rcvsim {

/// What a body is for, so a view can pick its look and an assessment what was hit.
enum class BodyRole : uint8_t {
  Terrain,
  Obstacle,
  Debris,
  Chassis,
  Wheel,
  Prop,
  Fragment,
  Plant,  ///< a tree trunk or a rock placed by the vegetation rules (drawn from its Plant)
};

/// Geometry kind of a collision shape.
enum class ShapeKind : uint8_t { Box, Sphere, ConvexHull, Heightfield, Compound };

/// One part of a compound shape, placed in the compound's frame.
struct CompoundChild {
  ShapeId shape;  ///< a registered convex shape
  Pose pose;      ///< where it sits in the compound's frame
};

/// Immutable description of a shape: enough to build it for the physics and to draw it.
struct ShapeInfo {
  ShapeKind kind = ShapeKind::Box;      ///< geometry kind
  Vec3 half_extents = Vec3::Zero();     ///< box half sizes; a heightfield's or compound's bounds
  double radius = 0.0;                  ///< sphere radius (m)
  std::vector<Vec3> hull_points;        ///< convex hull points in the body frame (m)
  std::vector<CompoundChild> children;  ///< a compound's parts, in child-index order
  double margin = 0.0;  ///< collision margin of a hull (m); 0 scales it with the hull's size
};

/// A box of these half sizes.
inline ShapeInfo boxShape(const Vec3& half_extents) {
  ShapeInfo shape;
  shape.half_extents = half_extents;
  return shape;
}
/// A sphere.
inline ShapeInfo sphereShape(double radius) {
  ShapeInfo shape;
  shape.kind = ShapeKind::Sphere;
  shape.half_extents = Vec3::Constant(radius);
  shape.radius = radius;
  return shape;
}
/// A hull margin small enough that the faces stay where the points put them (Bullet grows a
/// hull by its margin): the rig's hull, guards and spike, the ray-cast reference's body (m).
inline constexpr double kThinHullMargin = 0.005;
/// The convex hull of `points`; a margin of 0 scales it with the hull's size.
inline ShapeInfo hullShape(std::vector<Vec3> points, double margin = 0.0) {
  ShapeInfo shape;
  shape.kind = ShapeKind::ConvexHull;
  shape.hull_points = std::move(points);
  shape.margin = margin;
  return shape;
}

/// A compound of registered children (add them to `children`); `bounds` are its half sizes.
inline ShapeInfo compoundShape(const Vec3& bounds) {
  ShapeInfo shape = boxShape(bounds);
  shape.kind = ShapeKind::Compound;
  return shape;
}

/// Every shape and model file the bodies of a run may use, registered when it is built; a
/// snapshot's bodies name them by id, so a view can hold this once and look them up.
struct SceneModel {
  std::vector<ShapeInfo> shapes;    ///< indexed by ShapeId
  std::vector<std::string> meshes;  ///< model files, indexed by MeshId

  /// The shape `id` names; asserts that it is registered.
  const ShapeInfo& shape(ShapeId id) const {
    RCVSIM_ASSERT(id.index < shapes.size(), "unregistered shape id");
    return shapes[id.index];
  }
  /// The model file `id` names, or null for an invalid id.
  const std::string* mesh(MeshId id) const {
    if (!id.valid()) return nullptr;
    RCVSIM_ASSERT(id.index < meshes.size(), "unregistered mesh id");
    return &meshes[id.index];
  }
};

}  // namespace rcvsim
