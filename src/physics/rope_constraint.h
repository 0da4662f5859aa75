// Internal: a rope as a Bullet constraint. Bullet has no "at most L apart" joint (a
// point-to-point holds the distance at zero), so this one adds a single one-sided row while the
// rope is taut: it may pull the anchors together, never push them apart.
#pragma once

#include "bullet_world.h"

namespace rcvsim {

class RopeConstraint : public btTypedConstraint {
 public:
  RopeConstraint(btRigidBody& a, const btVector3& anchor_a, btRigidBody& b,
                 const btVector3& anchor_b, double length);

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0; }

  btVector3 worldAnchorA() const { return m_rbA.getWorldTransform() * anchor_a_; }
  btVector3 worldAnchorB() const { return m_rbB.getWorldTransform() * anchor_b_; }
  double length() const { return length_; }

 private:
  btVector3 anchor_a_, anchor_b_;
  double length_;
};

}  // namespace rcvsim
