#include "heightfield_collision.h"

#include "manifold_algorithm.h"
#include "motion_bound.h"

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btConvexConcaveCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <LinearMath/btAabbUtil2.h>

#include <algorithm>
#include <vector>

namespace rcvsim {

namespace {

// How far below the ground a sphere's centre may lie and still be pushed out of it, in radii: its
// box is grown upwards by as much, so the triangles over it are looked at.
constexpr btScalar kBuriedReach = 1;

// Bullet's sphere-triangle test (SphereTriangleDetector::collide) made one-sided, as the ground
// is: a centre below a triangle's plane, under the triangle, is pushed out along the triangle's
// upward normal, by its depth under the plane plus the radius. Bullet's test turns the normal
// round for a centre behind the plane, so a wheel centre under the ground was pushed further
// down (a spawn upright on a slope of 15 degrees or more buried the uphill track 0.6 m deep).
// Above the plane it is Bullet's test: the nearest point of the face, else of an edge (the
// nearest edge, where Bullet's takes the last one within reach). The triangle is in the field's
// frame, whose up is +z; `normal` is out of the ground.
bool sphereMeetsTriangle(const btVector3* t, const btVector3& centre, btScalar radius,
                         btScalar threshold, btVector3& point, btVector3& normal, btScalar& depth) {
  btVector3 face = (t[1] - t[0]).cross(t[2] - t[0]);
  const btScalar area2 = face.length2();
  if (area2 < SIMD_EPSILON * SIMD_EPSILON) return false;
  face /= btSqrt(area2);
  if (face.z() < 0) face = -face;
  const btScalar height = (centre - t[0]).dot(face);
  const btScalar reach = radius + threshold;
  if (height >= reach || height < -kBuriedReach * radius) return false;
  // inside the triangle seen along its normal: on the inner side of each edge
  bool inside = true;
  for (int i = 0; i < 3; ++i) {
    const btVector3 edge = t[(i + 1) % 3] - t[i];
    const btVector3 inward = face.cross(edge);
    const btScalar side = (centre - t[i]).dot(inward) * inward.dot(t[(i + 2) % 3] - t[i]);
    inside &= side >= 0;
  }
  if (height < 0) {
    // under the ground: out along the face, never further in
    if (!inside) return false;
    point = centre - face * height;
    normal = face;
    depth = height - radius;
    return true;
  }
  btVector3 nearest = centre - face * height;
  if (!inside) {
    btScalar best = reach * reach;
    bool found = false;
    for (int i = 0; i < 3; ++i) {
      const btVector3 a = t[i], edge = t[(i + 1) % 3] - t[i];
      const btScalar along =
          btClamped((centre - a).dot(edge) / edge.length2(), btScalar(0), btScalar(1));
      const btVector3 on_edge = a + edge * along;
      if ((centre - on_edge).length2() < best) {
        best = (centre - on_edge).length2();
        nearest = on_edge;
        found = true;
      }
    }
    if (!found) return false;
  }
  const btVector3 out = centre - nearest;
  const btScalar distance = out.length();
  if (distance >= reach) return false;
  point = nearest;
  normal = distance > SIMD_EPSILON ? out / distance : face;
  depth = distance - radius;
  return true;
}

// what btConvexTriangleCallback and btSphereTriangleCollisionAlgorithm do for each triangle,
// without making and freeing an algorithm for it, and with the one-sided test above
struct SphereTriangles : btTriangleCallback {
  const btCollisionObjectWrapper* sphere = nullptr;
  const btCollisionObjectWrapper* field = nullptr;
  btManifoldResult* result = nullptr;
  btPersistentManifold* manifold = nullptr;
  btVector3 aabb_min, aabb_max;
  btVector3 centre;  ///< the sphere's, in the field's frame
  btScalar radius = 0, threshold = 0;

  void processTriangle(btVector3* triangle, int part, int index) override {
    if (!TestTriangleAgainstAabb2(triangle, aabb_min, aabb_max)) return;
    btVector3 point, normal;
    btScalar depth;
    if (!sphereMeetsTriangle(triangle, centre, radius, threshold, point, normal, depth)) return;
    // the result reports the triangle in place of the heightfield, on whichever side it is
    if (result->getBody0Internal() == field->getCollisionObject())
      result->setShapeIdentifiersA(part, index);
    else
      result->setShapeIdentifiersB(part, index);
    const btTransform& to_world = field->getWorldTransform();
    result->addContactPoint(to_world.getBasis() * normal, to_world(point), depth);
  }
};

class SphereHeightfieldAlgorithm : public ManifoldAlgorithm {
 public:
  SphereHeightfieldAlgorithm(const btCollisionAlgorithmConstructionInfo& info,
                             const btCollisionObjectWrapper* body0,
                             const btCollisionObjectWrapper* body1, bool swapped)
      : ManifoldAlgorithm(info, body0, body1, (swapped ? body1 : body0)->getCollisionObject(),
                          (swapped ? body0 : body1)->getCollisionObject()),
        swapped_(swapped) {}

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo&,
                        btManifoldResult* result) override {
    SphereTriangles triangles;
    triangles.sphere = swapped_ ? body1 : body0;
    triangles.field = swapped_ ? body0 : body1;
    triangles.result = result;
    triangles.manifold = manifold_;
    const auto* field = static_cast<const btConcaveShape*>(triangles.field->getCollisionShape());
    const auto* sphere = static_cast<const btSphereShape*>(triangles.sphere->getCollisionShape());
    result->setPersistentManifold(manifold_);
    // the sphere in the heightfield's frame, its box grown by the triangles' margin and upwards
    // by the depth from which a buried sphere is still pushed out
    const btTransform sphere_in_field =
        triangles.field->getWorldTransform().inverse() * triangles.sphere->getWorldTransform();
    triangles.centre = sphere_in_field.getOrigin();
    triangles.radius = sphere->getRadius();
    triangles.threshold =
        manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
    sphere->getAabb(sphere_in_field, triangles.aabb_min, triangles.aabb_max);
    const btScalar extra = field->getMargin() + result->m_closestPointDistanceThreshold;
    triangles.aabb_max += btVector3(extra, extra, extra + kBuriedReach * triangles.radius);
    triangles.aabb_min -= btVector3(extra, extra, extra);
    manifold_->setBodies(triangles.sphere->getCollisionObject(),
                         triangles.field->getCollisionObject());
    field->processAllTriangles(&triangles, triangles.aabb_min, triangles.aabb_max);
    result->refreshContactPoints();
  }

 private:
  bool swapped_;
};

// the most the ground may fold under a hull that meets it with its corners (cosine of 1 degree)
constexpr btScalar kFlatEnough = 0.99985;

// A hull's corners against the triangles under it, in the heightfield's frame: for each triangle,
// each corner above it (seen from up) within reach of its plane. The contacts are gathered, not
// yet kept: they stand for the hull's contacts only where the ground under it is flat enough.
struct CornerTriangles : btTriangleCallback {
  struct Contact {
    btVector3 normal, point;  ///< out of the ground, on its margin (the field's frame)
    btScalar distance;
    int part, index;  ///< the triangle's
  };
  const std::vector<btVector3>* corners = nullptr;  ///< the hull's vertices in the field's frame
  std::vector<Contact>* contacts = nullptr;         ///< what was found
  btScalar margins = 0;                             ///< the hull's and the triangles' margins
  btScalar field_margin = 0;                        ///< the triangles' margin
  btScalar reach = 0;                               ///< farthest contact kept, beyond the margins
  std::vector<btVector3>* normals = nullptr;        ///< the triangles' so far, each once
  bool folded = false;  ///< two triangles under the hull differ by more than kFlatEnough

  void processTriangle(btVector3* t, int part, int index) override {
    if (folded) return;
    btVector3 normal = (t[1] - t[0]).cross(t[2] - t[0]);
    // a triangle seen edge on from above has no corner above it, and folds the ground
    if (std::abs(normal.z()) < SIMD_EPSILON) {
      folded = true;
      return;
    }
    if (normal.z() < 0) normal = -normal;
    normal.normalize();
    // against every triangle so far, not the first alone: two 0.8 degrees off the first on
    // opposite sides fold by 1.6. The list stays short: flat ground gives one normal, and the
    // range under a hull no wider than three cells holds some fifty triangles at most.
    for (const btVector3& other : *normals) {
      if (normal.dot(other) < kFlatEnough) {
        folded = true;
        return;
      }
    }
    if (std::find(normals->begin(), normals->end(), normal) == normals->end())
      normals->push_back(normal);
    // twice the triangle's area seen from above, signed: its corners' weights divide by it
    const btVector3 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const btScalar inverse_area = 1 / (e1.x() * e2.y() - e2.x() * e1.y());
    const btScalar top = std::max({t[0].z(), t[1].z(), t[2].z()});
    for (const btVector3& c : *corners) {
      // far above the triangle's highest point: no contact (over the triangle its plane lies
      // no higher, and the distance to it is the height above it times the normal's rise)
      if ((c.z() - top) * normal.z() > margins + reach) continue;
      // the corner's place in the triangle, from above: inside when both weights and their sum
      // lie in [0, 1]
      const btScalar dx = c.x() - t[0].x(), dy = c.y() - t[0].y();
      const btScalar w1 = (dx * e2.y() - e2.x() * dy) * inverse_area;
      const btScalar w2 = (e1.x() * dy - dx * e1.y()) * inverse_area;
      if (w1 < 0 || w2 < 0 || w1 + w2 > 1) continue;
      const btScalar height = normal.dot(c - t[0]);
      const btScalar distance = height - margins;
      if (distance > reach) continue;
      contacts->push_back({normal, c - normal * (height - field_margin), distance, part, index});
    }
  }
};

// Bullet's convex-concave algorithm with a tighter vertical range. Bullet picks the triangles
// by the convex's box turned with it, which for a long thin slide (the rig's guards, 3.9 m by
// 0.3 m) reaches centimetres below its lowest point at the first degree of pitch, and so ran GJK
// on some fifty triangles of flat ground 3 cm below each guard every step, none of them touching.
// Here the range is the convex's own lowest and highest points, grown by every margin and the
// contact threshold: a triangle outside it is farther away than any contact Bullet keeps, so
// skipping it changes no contact (and no state hash), only the time.
class ConvexHeightfieldAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  ConvexHeightfieldAlgorithm(const btCollisionAlgorithmConstructionInfo& info,
                             const btCollisionObjectWrapper* body0,
                             const btCollisionObjectWrapper* body1, bool swapped)
      : btActivatingCollisionAlgorithm(info, body0, body1),
        triangles_(info.m_dispatcher1, body0, body1, swapped),
        swapped_(swapped) {
    // the pair's shapes stay as they are: whether corners serve is decided once
    const auto& convex = *(swapped ? body1 : body0)->getCollisionShape();
    const auto& field = static_cast<const btHeightfieldTerrainShape&>(
        *(swapped ? body0 : body1)->getCollisionShape());
    if (smallHull(convex, field)) corner_reach_ = reachOf(convex);
  }

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& dispatch,
                        btManifoldResult* result) override {
    const btCollisionObjectWrapper* convex_wrap = swapped_ ? body1 : body0;
    const btCollisionObjectWrapper* field_wrap = swapped_ ? body0 : body1;
    const auto* field =
        static_cast<const btHeightfieldTerrainShape*>(field_wrap->getCollisionShape());
    const auto* convex = static_cast<const btConvexShape*>(convex_wrap->getCollisionShape());
    // what btConvexConcaveCollisionAlgorithm::processCollision does, but for the range passed
    result->setPersistentManifold(triangles_.m_manifoldPtr);
    triangles_.setTimeStepAndCounters(field->getMargin(), dispatch, convex_wrap, field_wrap,
                                      result);
    triangles_.m_manifoldPtr->setBodies(convex_wrap->getCollisionObject(),
                                        field_wrap->getCollisionObject());
    btVector3 aabb_min = triangles_.getAabbMin(), aabb_max = triangles_.getAabbMax();
    const int up = field->getUpAxis();
    const btTransform convex_in_field =
        field_wrap->getWorldTransform().inverse() * convex_wrap->getWorldTransform();
    const btVector3 up_in_convex = convex_in_field.getBasis().getRow(up);
    const btScalar highest =
        convex_in_field(convex->localGetSupportingVertexWithoutMargin(up_in_convex))[up];
    const btScalar lowest =
        convex_in_field(convex->localGetSupportingVertexWithoutMargin(-up_in_convex))[up];
    // a contact is kept up to the breaking threshold beyond both margins; 1 mm to spare
    const btScalar reach = convex->getMargin() + field->getMargin() +
                           triangles_.m_manifoldPtr->getContactBreakingThreshold() +
                           result->m_closestPointDistanceThreshold + btScalar(0.001);
    aabb_min[up] = std::max(aabb_min[up], lowest - reach);
    aabb_max[up] = std::min(aabb_max[up], highest + reach);
    const bool small = corner_reach_ >= 0;
    if (small && restsOnItsCorners(convex_wrap->getWorldTransform())) {
      // a piece at rest on the ground keeps its corners' contacts, moved with it
    } else if (aabb_min[up] <= aabb_max[up] &&
               !(small &&
                 touchCorners(*convex, convex_in_field, field_wrap, result, aabb_min, aabb_max))) {
      field->processAllTriangles(&triangles_, aabb_min, aabb_max);
      on_corners_ = false;
    } else {
      rest_origin_ = convex_wrap->getWorldTransform().getOrigin();
      rest_basis_.set(convex_wrap->getWorldTransform().getBasis());
      on_corners_ = true;
    }
    result->refreshContactPoints();
    triangles_.clearWrapperData();
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (triangles_.m_manifoldPtr) manifolds.push_back(triangles_.m_manifoldPtr);
  }

 private:
  // whether the hull touches the ground by the corners found last and has moved less than
  // kRestingTravel since
  bool restsOnItsCorners(const btTransform& now) const {
    if (!on_corners_ || triangles_.m_manifoldPtr->getNumContacts() == 0) return false;
    const btScalar travel = (now.getOrigin() - rest_origin_).length() +
                            corner_reach_ * rest_basis_.turnTo(now.getBasis());
    return travel < kRestingTravel;
  }

  // A hull no wider than three ground cells, on ground that folds by no more than a degree under
  // it, meets the ground with its corners: a fold of a degree under a face lets the ground into
  // it by at most a quarter of the hull's width times 1/60, some 6 mm, inside the margin the
  // pieces float by anyway. Debris and fragments are such pieces; the rig's hull and guards,
  // metres long over ridges and steps, keep GJK on every triangle, as a hull does over a fold.
  static bool smallHull(const btCollisionShape& convex, const btHeightfieldTerrainShape& field) {
    // a hull's points lie inside its margin, as the corners take them (a box's do not)
    if (field.getUpAxis() != 2 || convex.getShapeType() != CONVEX_HULL_SHAPE_PROXYTYPE)
      return false;
    btVector3 low, high;
    convex.getAabb(btTransform::getIdentity(), low, high);
    const btVector3 cell = field.getLocalScaling();
    return (high - low).length() <= 3 * std::min(cell.x(), cell.y());
  }

  // the corners' contacts kept, or false (and none kept) where the ground folds under the hull
  bool touchCorners(const btConvexShape& convex, const btTransform& convex_in_field,
                    const btCollisionObjectWrapper* field_wrap, btManifoldResult* result,
                    const btVector3& aabb_min, const btVector3& aabb_max) {
    const auto& hull = static_cast<const btConvexHullShape&>(convex);
    const auto* field =
        static_cast<const btHeightfieldTerrainShape*>(field_wrap->getCollisionShape());
    // scratch lists for every piece: the pool's element has no room for them
    thread_local std::vector<btVector3> corners, normals;
    thread_local std::vector<CornerTriangles::Contact> contacts;
    corners.clear();
    normals.clear();
    contacts.clear();
    for (int i = 0; i < hull.getNumVertices(); ++i) {
      btVector3 corner;
      hull.getVertex(i, corner);
      corners.push_back(convex_in_field(corner));
    }
    CornerTriangles triangles;
    triangles.corners = &corners;
    triangles.contacts = &contacts;
    triangles.normals = &normals;
    triangles.field_margin = field->getMargin();
    triangles.margins = convex.getMargin() + triangles.field_margin;
    triangles.reach = triangles_.m_manifoldPtr->getContactBreakingThreshold() +
                      result->m_closestPointDistanceThreshold;
    field->processAllTriangles(&triangles, aabb_min, aabb_max);
    if (triangles.folded) return false;
    const bool field_first = result->getBody0Internal() == field_wrap->getCollisionObject();
    const btTransform& to_world = field_wrap->getWorldTransform();
    for (const CornerTriangles::Contact& c : contacts) {
      if (field_first)
        result->setShapeIdentifiersA(c.part, c.index);
      else
        result->setShapeIdentifiersB(c.part, c.index);
      result->addContactPoint(to_world.getBasis() * c.normal, to_world(c.point), c.distance);
    }
    return true;
  }

  btConvexTriangleCallback triangles_;
  bool swapped_;
  btScalar corner_reach_ = -1;  ///< a small hull's reach; negative for one that takes GJK
  bool on_corners_ = false;     ///< whether the last contacts were its corners'
  btVector3 rest_origin_;       ///< where the hull was when its corners were last found
  CompactBasis rest_basis_;     ///< and how it was turned
};

}  // namespace

std::size_t largestHeightfieldAlgorithm() {
  return std::max(sizeof(SphereHeightfieldAlgorithm), sizeof(ConvexHeightfieldAlgorithm));
}

btCollisionAlgorithm* SphereHeightfieldCreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SphereHeightfieldAlgorithm));
  return new (memory) SphereHeightfieldAlgorithm(info, body0, body1, m_swapped);
}

btCollisionAlgorithm* ConvexHeightfieldCreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(ConvexHeightfieldAlgorithm));
  return new (memory) ConvexHeightfieldAlgorithm(info, body0, body1, m_swapped);
}

}  // namespace rcvsim
