// Internal: collision algorithms against the heightfield, registered with Bullet's dispatcher in
// place of its convex-concave one.
//
// - Spheres (the rig's wheels) go without Bullet's per-triangle dispatch. Bullet's convex-concave
//   path looks an algorithm up, allocates it from the pool, runs it and frees it again for every
//   triangle under every wheel: a third of the rig's collision time went there (perf:
//   btConvexTriangleCallback::processTriangle). This one walks the same triangles in the same
//   order and runs Bullet's sphere-triangle test on each into the same manifold, made one-sided
//   as the ground is: a centre under the ground is pushed out, never further in (Bullet's test is
//   two-sided). Above the ground the contacts are Bullet's, but that a sphere past a face meets
//   its nearest edge rather than the last edge within reach.
// - Small hulls (debris, fragments: no wider than three ground cells) on ground that folds by no
//   more than a degree under them meet it with their corners, one pass over the triangles under
//   them, in place of GJK on each triangle (half of a heap's collision time), and a piece at
//   rest (moved under 1 mm since) keeps those contacts, moved with it. Where the ground folds
//   more, they take the path below.
// - Other convex shapes keep Bullet's per-triangle path over fewer triangles: those within reach
//   of the shape's own lowest and highest points, not of its turned bounding box (the same
//   contacts, to the bit).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <cstddef>

namespace rcvsim {

/// The size of the largest algorithm here, for the dispatcher's pool.
std::size_t largestHeightfieldAlgorithm();

/// Creates the sphere-heightfield algorithm; `swapped` when the heightfield is the pair's first.
struct SphereHeightfieldCreateFunc : btCollisionAlgorithmCreateFunc {
  explicit SphereHeightfieldCreateFunc(bool swapped) { m_swapped = swapped; }
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
};

/// Creates the convex-heightfield algorithm (hulls and boxes: guards, debris, props).
struct ConvexHeightfieldCreateFunc : btCollisionAlgorithmCreateFunc {
  explicit ConvexHeightfieldCreateFunc(bool swapped) { m_swapped = swapped; }
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
};

}  // namespace rcvsim
