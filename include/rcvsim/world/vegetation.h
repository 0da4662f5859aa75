// Vegetation and rocks placed procedurally by the surface layers' densities: only on ground that
// supports them, clumped by noise, clear of what a scenario puts on the ground.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rcvsim/core/heightfield.h"
#include "rcvsim/world/surface.h"

namespace rcvsim {

/// One plant or rock standing on the ground.
struct Plant {
  PlantKind kind = PlantKind::Grass;  ///< what it is
  Vec3 position = Vec3::Zero();       ///< foot on the ground (m)
  double yaw = 0.0;                   ///< turn about z (rad)
  double scale = 1.0;                 ///< size relative to its model
};

/// A circle kept free of plants.
struct KeepOut {
  Zone zone;               ///< where
  bool all_plants = true;  ///< false: only trees and rocks are kept out (grass may grow)
};

/// Places the plants of every layer on `terrain`: about each layer's density per kind where
/// that layer lies, none on ground that cannot support the kind (see groundSupports), none in a
/// keep-out circle. The same inputs give the same plants. At most about half a million plants
/// of a kind are placed (a 128 m yard of grass at 60 per 100 m^2 has 10 000): denser asks on
/// larger terrain are thinned evenly.
std::vector<Plant> placeVegetation(const Heightfield& terrain,
                                   const std::vector<SurfaceLayer>& layers,
                                   const std::vector<KeepOut>& keep_out, uint64_t seed);

/// About how many plants of each kind placeVegetation places on a terrain of this size, before
/// keep-outs and slopes take theirs (so at most about this many): the cost of a scenario can be
/// told before it is built.
std::array<double, kPlantKinds> expectedPlants(double width, double depth,
                                               const std::vector<SurfaceLayer>& layers);

}  // namespace rcvsim
