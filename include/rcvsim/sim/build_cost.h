// What building a simulation will cost, told from its definition before anything is built: a
// scenario asking for millions of plants or bodies is refused with the reason, not started.
#pragma once

#include <array>
#include <vector>

#include "rcvsim/core/result.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/scenario/simulation_def.h"
#include "rcvsim/world/surface.h"

namespace rcvsim {

/// Counts and estimates for one simulation def on a terrain of a given size.
struct BuildCost {
  double terrain_cells = 0;                  ///< heightfield samples
  std::array<double, kPlantKinds> plants{};  ///< plants of each kind, about
  double plant_bodies = 0;                   ///< trees and rocks: static collision bodies
  double debris = 0;                         ///< loose rubble pieces
  double fragment_cells = 0;                 ///< fragment shapes cut at load
  double memory_mb = 0;                      ///< resident memory to build and draw it, about
  double seconds = 0;                        ///< time to build it on a 2-core laptop, about
  double terrain_seconds = 0;                ///< of which the terrain, about
  double plant_seconds = 0;                  ///< of which the plants, about
  double body_seconds = 0;                   ///< of which debris, fragments and props, about
  /// All plants.
  double totalPlants() const;
};

/// Limits no scenario may pass: past them a build would take minutes and gigabytes.
struct BuildLimits {
  double max_terrain_cells = 2049.0 * 2049.0;  ///< the loader's largest terrain
  double max_plants = 400000;                  ///< all kinds together
  double max_plant_bodies = 40000;             ///< trees and rocks
  double max_bodies = 20000;                   ///< debris, fragment shapes and props
  double warn_seconds = 2.0;                   ///< a build this slow shows its progress
};

/// The cost of building `def` on a terrain of `width` x `depth` metres sampled every `spacing`.
BuildCost estimateBuildCost(const SimulationDef& def, double width, double depth, double spacing);
/// The cost of building a loaded scenario, on its terrain's extent and spacing.
BuildCost estimateBuildCost(const Scenario& scenario);
/// One error per limit the cost passes, naming what to change.
std::vector<Error> buildCostErrors(const BuildCost& cost, const BuildLimits& limits = {});

}  // namespace rcvsim
