// What a frame draws of the things that move, as plain data (internal, no GL): the scene
// extractor fills it from a snapshot and the scene batch uploads it once for every view.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/render/model.h"

namespace rcvsim::render {

/// A mesh placed in the world for one frame: world = rotation * (scale .* local) + translation.
struct Placement {
  const ModelPart* mesh = nullptr;                         ///< what is drawn
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  ///< its turn
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();   ///< where it stands (m)
  Eigen::Vector3f scale = Eigen::Vector3f::Ones();         ///< along its own axes
  uint32_t rgba = 0;         ///< colour, red in the lowest byte; 0 keeps the mesh's own colour
  bool belt = false;         ///< striped track belt, scrolled by belt_offset
  float belt_offset = 0.0f;  ///< how far the belt's stripes have moved (m)
  /// A prop's model parts (or a hull) and the box that stands in for them share a group (-1:
  /// none): a view draws the box where the group's bounds are under kDetailPixels in radius on
  /// its screen
  int detail_group = -1;
  bool stand_in = false;  ///< true for the box, false for the model's parts
};

/// Radius on screen (px) under which a prop or a hull is drawn as its box: a barrel's 368
/// triangles make a 16 px disc then, and a small window sees most props and debris that small.
inline constexpr float kDetailPixels = 8.0f;
/// Radius on screen (px) under which a placement is not drawn at all: a stone of the rubble
/// 40 m from a small window.
inline constexpr float kLeastPixels = 0.25f;

/// A simulation vector as the renderer's single precision.
inline Eigen::Vector3f toFloat(const Vec3& v) {
  return v.cast<float>();
}

/// Every placement of one frame, in the order they were made.
using DrawList = std::vector<Placement>;

/// Unit cube (-0.5 .. 0.5), flat-shaded.
ModelPart makeCube();
/// Unit sphere, smooth-shaded.
ModelPart makeSphere();
/// Flat-shaded convex hull of up to 64 points (their bounding box beyond that).
ModelPart makeConvexHull(const std::vector<Eigen::Vector3f>& points);

}  // namespace rcvsim::render
