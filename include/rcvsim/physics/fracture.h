// Pre-fracturing of box props into convex Voronoi fragments; Bullet stays inside src/physics.
#pragma once

#include <cstdint>
#include <vector>

#include "rcvsim/core/math.h"

namespace rcvsim {

/// One convex fragment of a broken prop, in the prop's body frame.
struct Fragment {
  std::vector<Vec3> points;      ///< hull vertices, relative to centroid (m)
  Vec3 centroid = Vec3::Zero();  ///< centre of volume in the prop's body frame (m)
  double volume = 0.0;           ///< m^3
};

/// How to cut a prop.
struct FractureSettings {
  int pieces = 24;               ///< number of Voronoi seeds (cells); values below 1 act as 1
  uint64_t seed = 1;             ///< PRNG seed: same seed, same fragments
  int neighbours = 12;           ///< K nearest seeds whose bisectors clip a cell
  double weld_tolerance = 1e-6;  ///< m: vertices this close merge; plane-inside tolerance
};

/// Voronoi cells of a box (half extents), clipped to it; every cell convex, they tile the box.
/// The box is centred on the body-frame origin and axis-aligned. Deterministic for a given
/// `settings` (own PRNG, no std distributions).
std::vector<Fragment> fractureBox(const Vec3& half_extents, const FractureSettings& settings);

}  // namespace rcvsim
