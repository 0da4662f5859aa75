#include "rope_constraint.h"

namespace rcvsim {

namespace {
// the row switches on this close to full length, so a rope going taut is caught the step before
constexpr double kEngageSlack = 0.01;
// share of the length error corrected per step; the rest is left to the next steps, as with
// Bullet's own joints (ERP)
constexpr double kErrorReduction = 0.2;
}  // namespace

RopeConstraint::RopeConstraint(btRigidBody& a, const btVector3& anchor_a, btRigidBody& b,
                               const btVector3& anchor_b, double length)
    : btTypedConstraint(CONTACT_CONSTRAINT_TYPE, a, b),
      anchor_a_(anchor_a),
      anchor_b_(anchor_b),
      length_(length) {}

void RopeConstraint::getInfo1(btConstraintInfo1* info) {
  const double distance = (worldAnchorB() - worldAnchorA()).length();
  info->m_numConstraintRows = distance > length_ - kEngageSlack ? 1 : 0;
  info->nub = 0;  // the row is one-sided (lower bound 0): not a bounded equality
}

void RopeConstraint::getInfo2(btConstraintInfo2* info) {
  const btVector3 a = worldAnchorA(), b = worldAnchorB();
  const btVector3 delta = b - a;
  const double distance = delta.length();
  if (distance < 1e-9) return;
  const btVector3 n = delta / distance;
  const btVector3 ra = a - m_rbA.getCenterOfMassPosition();
  const btVector3 rb = b - m_rbB.getCenterOfMassPosition();
  // J v = n.(v_a - v_b) at the anchors; a positive impulse pulls a towards b and b towards a
  info->m_J1linearAxis[0] = n.x();
  info->m_J1linearAxis[1] = n.y();
  info->m_J1linearAxis[2] = n.z();
  const btVector3 ja = ra.cross(n), jb = -rb.cross(n);
  for (int i = 0; i < 3; ++i) {
    info->m_J1angularAxis[i] = ja[i];
    info->m_J2linearAxis[i] = -n[i];
    info->m_J2angularAxis[i] = jb[i];
  }
  info->m_constraintError[0] = kErrorReduction * info->fps * (distance - length_);
  info->m_lowerLimit[0] = 0;
  info->m_upperLimit[0] = SIMD_INFINITY;
}

}  // namespace rcvsim
