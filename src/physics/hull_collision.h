// Internal: the collision algorithm for two convex hulls (debris, fragments, the rig's guards and
// hull against them), registered with Bullet's dispatcher in place of its convex-convex one.
//
// Bullet runs GJK on every pair whose boxes overlap, every step. In a heap of 300 rocks that is
// some 2,900 pairs a step of which about 240 touch. This one runs the same GJK a little farther
// (a lookahead beyond the contact threshold), remembers how far apart a separated pair was and
// where both stood, and skips the pair until they could have moved that far together: the
// relative travel of the centres plus each hull's turn times its reach. A skipped pair is one
// GJK would have found apart, so it makes no contact either way. Two touching hulls that have
// moved under 1 mm against each other since keep their contacts, moved with them.
#pragma once

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <btBulletDynamicsCommon.h>

#include <cstddef>

namespace rcvsim {

/// The algorithm's size, for the dispatcher's pool.
std::size_t hullPairAlgorithmSize();

/// Creates the hull-hull algorithm.
struct HullPairCreateFunc : btCollisionAlgorithmCreateFunc {
  /// The penetration solver GJK hands deep contacts to (Bullet's EPA, the configuration's).
  explicit HullPairCreateFunc(btConvexPenetrationDepthSolver* depth_solver)
      : depth_solver_(depth_solver) {}
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;

 private:
  btConvexPenetrationDepthSolver* depth_solver_;
};

}  // namespace rcvsim
