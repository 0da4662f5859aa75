// Internal to src/physics: belts, the surfaces of compound children that move round an axle of
// their body as a track's belt does, given to Bullet's solver as contact motion.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <cstdint>
#include <vector>

namespace rcvsim {

/// One belt as the solver sees it.
struct Belt {
  const btCollisionObject* body = nullptr;  ///< null once its body is gone
  uint32_t child_mask = 0;                  ///< the compound children it runs over
  btVector3 axle{0, 1, 0};                  ///< in the body's frame, a unit vector
  double lateral_friction_scale = 1.0;      ///< friction along the axle, as a share
  double contact_stiffness = 0.0;  ///< of each contact (N/m); 0: as rigid as the solver makes it
  double contact_damping = 0.0;    ///< of each contact (N s/m), with a stiffness
  double speed = 0.0;              ///< surface speed for the next step (m/s)
  double max_force = 0.0;          ///< the most it pushes with in all (N)
  double grip = 0.0;  ///< its contacts' friction times their normal impulse (N s), held a little
  double load = 0.0;  ///< its contacts' normal impulse, last step (N s)
};

/// Bullet's sequential-impulse solver that turns each contact on a belt into a conveyor before
/// it solves a group: friction along the belt towards its speed within the belt's force, and a
/// share of it across. After the group it weighs each belt's contacts for the next step.
class BeltSolver : public btSequentialImpulseConstraintSolver {
 public:
  /// Belts the world owns; the solver reads them at every step.
  explicit BeltSolver(std::vector<Belt>& belts) : belts_(belts) {}

  btScalar solveGroup(btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds,
                      int manifold_count, btTypedConstraint** constraints, int constraint_count,
                      const btContactSolverInfo& info, btIDebugDraw* debug,
                      btDispatcher* dispatcher) override;

 private:
  void driveBelts(btPersistentManifold** manifolds, int manifold_count, double dt);
  void weighBelts(btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds,
                  int manifold_count);

  std::vector<Belt>& belts_;
};

}  // namespace rcvsim
