// Internal: collision algorithms against the heightfield, registered with Bullet's dispatcher in
// place of its convex-concave one. Both make the contacts Bullet makes, to the bit; they only
// spend less time finding them.
//
// - Spheres (the rig's wheels) go without Bullet's per-triangle dispatch. Bullet's convex-concave
//   path looks an algorithm up, allocates it from the pool, runs it and frees it again for every
//   triangle under every wheel: a third of the rig's collision time went there (perf:
//   btConvexTriangleCallback::processTriangle). This one walks the same triangles in the same
//   order and runs Bullet's own sphere-triangle test on each into the same manifold.
// - Other convex shapes keep Bullet's per-triangle path over fewer triangles: those within reach
//   of the shape's own lowest and highest points, not of its turned bounding box.
#pragma once

#include <btBulletDynamicsCommon.h>

namespace rcvsim {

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
