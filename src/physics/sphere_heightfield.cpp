#include "sphere_heightfield.h"

#include <BulletCollision/CollisionDispatch/SphereTriangleDetector.h>
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btConvexConcaveCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <LinearMath/btAabbUtil2.h>

namespace rcvsim {

namespace {

// what btConvexTriangleCallback and btSphereTriangleCollisionAlgorithm do for each triangle,
// without making and freeing an algorithm for it
struct SphereTriangles : btTriangleCallback {
  const btCollisionObjectWrapper* sphere = nullptr;
  const btCollisionObjectWrapper* field = nullptr;
  btManifoldResult* result = nullptr;
  btPersistentManifold* manifold = nullptr;
  btVector3 aabb_min, aabb_max;
  btScalar triangle_margin = 0;
  btIDebugDraw* debug_draw = nullptr;

  void processTriangle(btVector3* triangle, int part, int index) override {
    if (!TestTriangleAgainstAabb2(triangle, aabb_min, aabb_max)) return;
    btTriangleShape shape(triangle[0], triangle[1], triangle[2]);
    shape.setMargin(triangle_margin);
    btCollisionObjectWrapper wrap(field, &shape, field->getCollisionObject(),
                                  field->getWorldTransform(), part, index);
    // the result reports the triangle in place of the heightfield, on whichever side it is
    const bool field_first = result->getBody0Internal() == field->getCollisionObject();
    const btCollisionObjectWrapper* held =
        field_first ? result->getBody0Wrap() : result->getBody1Wrap();
    if (field_first) {
      result->setBody0Wrap(&wrap);
      result->setShapeIdentifiersA(part, index);
    } else {
      result->setBody1Wrap(&wrap);
      result->setShapeIdentifiersB(part, index);
    }
    result->setPersistentManifold(manifold);
    SphereTriangleDetector detector(
        static_cast<btSphereShape*>(const_cast<btCollisionShape*>(sphere->getCollisionShape())),
        &shape, manifold->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_maximumDistanceSquared = btScalar(BT_LARGE_FLOAT);
    input.m_transformA = sphere->getWorldTransform();
    input.m_transformB = wrap.getWorldTransform();
    detector.getClosestPoints(input, *result, debug_draw, false);
    if (field_first)
      result->setBody0Wrap(held);
    else
      result->setBody1Wrap(held);
  }
};

class SphereHeightfieldAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  SphereHeightfieldAlgorithm(const btCollisionAlgorithmConstructionInfo& info,
                             const btCollisionObjectWrapper* body0,
                             const btCollisionObjectWrapper* body1, bool swapped)
      : btActivatingCollisionAlgorithm(info, body0, body1), swapped_(swapped) {
    const btCollisionObjectWrapper* sphere = swapped ? body1 : body0;
    const btCollisionObjectWrapper* field = swapped ? body0 : body1;
    manifold_ =
        m_dispatcher->getNewManifold(sphere->getCollisionObject(), field->getCollisionObject());
    m_dispatcher->clearManifold(manifold_);
  }
  ~SphereHeightfieldAlgorithm() override {
    m_dispatcher->clearManifold(manifold_);
    m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& dispatch,
                        btManifoldResult* result) override {
    SphereTriangles triangles;
    triangles.sphere = swapped_ ? body1 : body0;
    triangles.field = swapped_ ? body0 : body1;
    triangles.result = result;
    triangles.manifold = manifold_;
    triangles.debug_draw = dispatch.m_debugDraw;
    const auto* field = static_cast<const btConcaveShape*>(triangles.field->getCollisionShape());
    triangles.triangle_margin = field->getMargin();
    result->setPersistentManifold(manifold_);
    // the sphere's box in the heightfield's frame, grown by the triangles' margin
    const btTransform sphere_in_field =
        triangles.field->getWorldTransform().inverse() * triangles.sphere->getWorldTransform();
    triangles.sphere->getCollisionShape()->getAabb(sphere_in_field, triangles.aabb_min,
                                                   triangles.aabb_max);
    const btScalar extra = triangles.triangle_margin + result->m_closestPointDistanceThreshold;
    triangles.aabb_max += btVector3(extra, extra, extra);
    triangles.aabb_min -= btVector3(extra, extra, extra);
    manifold_->setBodies(triangles.sphere->getCollisionObject(),
                         triangles.field->getCollisionObject());
    field->processAllTriangles(&triangles, triangles.aabb_min, triangles.aabb_max);
    result->refreshContactPoints();
  }

  // the rig's bodies run without continuous collision detection
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    manifolds.push_back(manifold_);
  }

 private:
  btPersistentManifold* manifold_ = nullptr;
  bool swapped_;
};

// the dispatcher's pool holds elements as large as Bullet's own algorithms; this one must fit
static_assert(sizeof(SphereHeightfieldAlgorithm) <= sizeof(btConvexConcaveCollisionAlgorithm));

}  // namespace

btCollisionAlgorithm* SphereHeightfieldCreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SphereHeightfieldAlgorithm));
  return new (memory) SphereHeightfieldAlgorithm(info, body0, body1, m_swapped);
}

}  // namespace rcvsim
