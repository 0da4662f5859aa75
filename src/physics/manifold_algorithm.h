// Internal: the common part of rcvsim's collision algorithms, each of which keeps one contact
// manifold of its own and does no continuous collision detection.
#pragma once

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <btBulletDynamicsCommon.h>

namespace rcvsim {

/// A collision algorithm with a manifold of its own between two objects, in the order given.
class ManifoldAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  /// Takes a manifold from the dispatcher for `first` and `second`.
  ManifoldAlgorithm(const btCollisionAlgorithmConstructionInfo& info,
                    const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                    const btCollisionObject* first, const btCollisionObject* second)
      : btActivatingCollisionAlgorithm(info, body0, body1) {
    manifold_ = m_dispatcher->getNewManifold(first, second);
    m_dispatcher->clearManifold(manifold_);
  }
  ~ManifoldAlgorithm() override {
    m_dispatcher->clearManifold(manifold_);
    m_dispatcher->releaseManifold(manifold_);
  }

  /// The rig and the pieces run without continuous collision detection.
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    manifolds.push_back(manifold_);
  }

 protected:
  btPersistentManifold* manifold_ = nullptr;  ///< the algorithm's own
};

}  // namespace rcvsim
