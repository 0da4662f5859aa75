#include "hull_collision.h"

#include "manifold_algorithm.h"
#include "motion_bound.h"

#include <BulletCollision/CollisionDispatch/btConvexConcaveCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>

namespace rcvsim {

namespace {

// how far beyond the contact threshold GJK measures a separated pair (m): the farther, the
// longer a pair may be skipped, and the longer GJK works on pairs that will not touch soon
constexpr btScalar kLookahead = 0.05;

// passes GJK's contacts on to the manifold and remembers the nearest distance it reported
struct NearestResult : btDiscreteCollisionDetectorInterface::Result {
  explicit NearestResult(btManifoldResult* out) : out(out) {}
  void setShapeIdentifiersA(int part, int index) override {
    out->setShapeIdentifiersA(part, index);
  }
  void setShapeIdentifiersB(int part, int index) override {
    out->setShapeIdentifiersB(part, index);
  }
  void addContactPoint(const btVector3& normal, const btVector3& point, btScalar depth) override {
    nearest = std::min(nearest, depth);
    out->addContactPoint(normal, point, depth);
  }
  btManifoldResult* out;
  btScalar nearest = BT_LARGE_FLOAT;
};

class HullPairAlgorithm : public ManifoldAlgorithm {
 public:
  HullPairAlgorithm(const btCollisionAlgorithmConstructionInfo& info,
                    const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                    btConvexPenetrationDepthSolver* depth_solver)
      : ManifoldAlgorithm(info, body0, body1, body0->getCollisionObject(),
                          body1->getCollisionObject()),
        depth_solver_(depth_solver) {
    reach_[0] = reachOf(*body0->getCollisionShape());
    reach_[1] = reachOf(*body1->getCollisionShape());
  }

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& dispatch,
                        btManifoldResult* result) override {
    result->setPersistentManifold(manifold_);
    const btTransform& a = body0->getWorldTransform();
    const btTransform& b = body1->getWorldTransform();
    const bool touching = manifold_->getNumContacts() > 0;
    if (clearance_ >= 0) {
      // how far any point of one can have come towards the other since they were measured
      const btVector3 apart = a.getOrigin() - b.getOrigin();
      const btScalar travel = (apart - last_apart_).length() +
                              reach_[0] * last_basis_[0].turnTo(a.getBasis()) +
                              reach_[1] * last_basis_[1].turnTo(b.getBasis());
      if (travel < clearance_) return;
      // two at rest on each other keep the contacts GJK gave them, moved with them
      if (touching && travel < kRestingTravel) {
        result->refreshContactPoints();
        return;
      }
    }
    const auto* shape0 = static_cast<const btConvexShape*>(body0->getCollisionShape());
    const auto* shape1 = static_cast<const btConvexShape*>(body1->getCollisionShape());
    btVoronoiSimplexSolver simplex;
    btGjkPairDetector gjk(shape0, shape1, &simplex, depth_solver_);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    const btScalar threshold =
        manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
    const btScalar range = shape0->getMargin() + shape1->getMargin() + threshold + kLookahead;
    input.m_maximumDistanceSquared = range * range;
    input.m_transformA = a;
    input.m_transformB = b;
    NearestResult nearest(result);
    gjk.getClosestPoints(input, nearest, dispatch.m_debugDraw);
    result->refreshContactPoints();
    // a pair nearer than the threshold is measured again every step, as Bullet does
    clearance_ =
        std::max<btScalar>(std::min(nearest.nearest, threshold + kLookahead) - threshold, 0);
    last_apart_ = a.getOrigin() - b.getOrigin();
    last_basis_[0].set(a.getBasis());
    last_basis_[1].set(b.getBasis());
  }

 private:
  btConvexPenetrationDepthSolver* depth_solver_;
  btScalar reach_[2] = {0, 0};  ///< each hull's reach
  /// how far they may close before a contact could be kept (m); negative before GJK first ran
  btScalar clearance_ = -1;
  btVector3 last_apart_;        ///< body 0's origin less body 1's when last measured
  CompactBasis last_basis_[2];  ///< both orientations when last measured
};

}  // namespace

std::size_t hullPairAlgorithmSize() {
  return sizeof(HullPairAlgorithm);
}

btCollisionAlgorithm* HullPairCreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(HullPairAlgorithm));
  return new (memory) HullPairAlgorithm(info, body0, body1, depth_solver_);
}

}  // namespace rcvsim
