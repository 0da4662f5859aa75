// Internal: how far a body can have moved since a collision algorithm last looked at it, so an
// algorithm can skip work that the motion cannot have changed.
#pragma once

#include <btBulletDynamicsCommon.h>

namespace rcvsim {

/// An orientation kept in single precision: it only bounds how far a body has turned, against
/// clearances of a millimetre and more, and the algorithms' pool elements are small.
struct CompactBasis {
  float m[9] = {};
  /// Keeps `basis`.
  void set(const btMatrix3x3& basis) {
    for (int i = 0; i < 9; ++i) m[i] = float(basis[i / 3][i % 3]);
  }
  /// How far the turn from the kept basis to `now` moves a point at unit distance, at most: the
  /// difference's Frobenius norm bounds its spectral norm (no angles, no trigonometry), plus
  /// what single precision can hide.
  btScalar turnTo(const btMatrix3x3& now) const {
    btScalar sum = 0;
    for (int i = 0; i < 9; ++i) {
      const btScalar d = now[i / 3][i % 3] - btScalar(m[i]);
      sum += d * d;
    }
    return btSqrt(sum) + btScalar(1e-5);
  }
};

/// How far two touching bodies may move against each other before their contacts are looked for
/// again; until then the contacts they have are moved with them (m).
inline constexpr btScalar kRestingTravel = 0.001;

/// A hull's reach: the farthest any point of it (margin included) lies from its frame's origin.
inline btScalar reachOf(const btCollisionShape& shape) {
  btVector3 centre;
  btScalar radius;
  shape.getBoundingSphere(centre, radius);
  return centre.length() + radius;
}

}  // namespace rcvsim
