// Internal: spheres (the rig's wheels) against the heightfield without Bullet's per-triangle
// dispatch. Bullet's convex-concave path looks an algorithm up, allocates it from the pool,
// runs it and frees it again for every triangle under every wheel: a third of the rig's
// collision time went there (perf: btConvexTriangleCallback::processTriangle). This one walks
// the same triangles in the same order and runs Bullet's own sphere-triangle test on each into
// the same manifold, so the contacts, and every state hash, are the ones Bullet made.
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

}  // namespace rcvsim
