#include "belt_solver.h"

#include <algorithm>

#include "bullet_world.h"

namespace rcvsim {

namespace {

// the least share of a belt's grip a contact drives with: a friction row needs a direction, and
// one much shorter than a unit makes the solver's effective mass ill conditioned
constexpr double kLeastShare = 1e-3;
// How much of its last grip a belt keeps a step when its contacts give less. A wheel rolling
// from one ground triangle to the next can lose its contact points for a step; without this
// the belt would then put its whole force through a quarter of its contacts.
constexpr double kGripHold = 0.9;

// the belts of a body, or null for a body without any
const std::vector<uint32_t>* beltsOf(const btCollisionObject* body) {
  const auto* material = static_cast<const ContactMaterial*>(body->getUserPointer());
  return material && !material->belts.empty() ? &material->belts : nullptr;
}

// of a body's belts, the one over compound child `child`, or null
Belt* beltAt(std::vector<Belt>& belts, const std::vector<uint32_t>* own, int child) {
  if (!own || child < 0 || child > 30) return nullptr;
  for (uint32_t index : *own)
    if (belts[index].child_mask >> child & 1) return &belts[index];
  return nullptr;
}

// calls visit(belt, point, side) for each point of the manifolds on a belt; side is +1 where the
// belt is body 0's, -1 where it is body 1's. A manifold between bodies without belts (every one
// in a heap of rubble) is passed over whole.
template <typename Visit>
void forEachBeltPoint(std::vector<Belt>& belts, btPersistentManifold** manifolds, int count,
                      Visit&& visit) {
  for (int m = 0; m < count; ++m) {
    btPersistentManifold* manifold = manifolds[m];
    const std::vector<uint32_t>* first = beltsOf(manifold->getBody0());
    const std::vector<uint32_t>* second = beltsOf(manifold->getBody1());
    if (!first && !second) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      btManifoldPoint& point = manifold->getContactPoint(p);
      if (Belt* belt = beltAt(belts, first, point.m_index0))
        visit(*belt, point, 1.0);
      else if (Belt* other = beltAt(belts, second, point.m_index1))
        visit(*other, point, -1.0);
    }
  }
}

}  // namespace

btScalar BeltSolver::solveGroup(btCollisionObject** bodies, int body_count,
                                btPersistentManifold** manifolds, int manifold_count,
                                btTypedConstraint** constraints, int constraint_count,
                                const btContactSolverInfo& info, btIDebugDraw* debug,
                                btDispatcher* dispatcher) {
  if (!belts_.empty()) driveBelts(manifolds, manifold_count, info.m_timeStep);
  const btScalar residual = btSequentialImpulseConstraintSolver::solveGroup(
      bodies, body_count, manifolds, manifold_count, constraints, constraint_count, info, debug,
      dispatcher);
  if (!belts_.empty()) weighBelts(bodies, body_count, manifolds, manifold_count);
  return residual;
}

void BeltSolver::driveBelts(btPersistentManifold** manifolds, int manifold_count, double dt) {
  forEachBeltPoint(
      belts_, manifolds, manifold_count, [dt](Belt& belt, btManifoldPoint& point, double side) {
        // the rubber's give: the solver turns it into the row's softness and its correction of
        // the depth, so a wheel meeting an edge is stopped over a few steps, not one
        if (belt.contact_stiffness > 0) {
          point.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
          point.m_combinedContactStiffness1 = belt.contact_stiffness;
          point.m_combinedContactDamping1 = belt.contact_damping;
        }
        // Bullet's normal points into body 0; `side` turns it into the belt's body
        const btVector3 normal = side * point.m_normalWorldOnB;
        btVector3 along = (belt.body->getWorldTransform().getBasis() * belt.axle).cross(normal);
        if (along.length2() < 1e-6) {
          // touching the belt's edge face on: plain friction
          point.m_contactPointFlags &= ~BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
          return;
        }
        along.normalize();
        // The belt's force is shared among its contacts by their grip, as a track's belt pushes
        // where it is loaded. A friction direction shorter than a unit scales that row's limit and
        // nothing else (the solver's answer along it is the same), so it caps the drive.
        const double reach = dt * belt.max_force;
        const double share = belt.grip > reach ? std::max(reach / belt.grip, kLeastShare) : 1.0;
        point.m_lateralFrictionDir1 = share * along;
        point.m_lateralFrictionDir2 = belt.lateral_friction_scale * along.cross(normal);
        // the row's target is body 0's speed against body 1's along the first direction
        point.m_contactMotion1 = side * share * belt.speed;
        point.m_contactMotion2 = 0;
        point.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
      });
}

void BeltSolver::weighBelts(btCollisionObject** bodies, int body_count,
                            btPersistentManifold** manifolds, int manifold_count) {
  // only the belts of bodies this group solved: a group's bodies carry all their contacts
  std::vector<double> held(belts_.size(), 0.0);
  for (size_t i = 0; i < belts_.size(); ++i) {
    Belt& belt = belts_[i];
    if (std::find(bodies, bodies + body_count, belt.body) == bodies + body_count) continue;
    held[i] = belt.grip;
    belt.grip = belt.load = 0;
  }
  forEachBeltPoint(belts_, manifolds, manifold_count,
                   [](Belt& belt, btManifoldPoint& point, double) {
                     const double impulse = std::max<btScalar>(point.m_appliedImpulse, 0);
                     belt.grip += point.m_combinedFriction * impulse;
                     belt.load += impulse;
                   });
  for (size_t i = 0; i < belts_.size(); ++i)
    belts_[i].grip = std::max(belts_[i].grip, kGripHold * held[i]);
}

}  // namespace rcvsim
