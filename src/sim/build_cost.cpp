#include "rcvsim/sim/build_cost.h"

#include <cstdio>
#include <numeric>

#include "rcvsim/world/vegetation.h"

namespace rcvsim {

namespace {

// measured on this project's 2-core machine with llvmpipe, headless with one frame drawn
// (/usr/bin/time on scenarios of one kind of thing each, minus an empty 128 m yard): what one
// more of each thing costs to build and draw, in seconds and bytes
constexpr double kSecondsPerCell = 3.0e-7, kBytesPerCell = 90;
constexpr double kSecondsPerPlant = 8.0e-7, kBytesPerPlant = 100;
constexpr double kSecondsPerBody = 6.0e-5, kBytesPerBody = 8000;
constexpr double kBaseSeconds = 0.2, kBaseMb = 120;
constexpr int kMostFragmentsPerProp = 30;  // glass, the finest-cut material

std::string formatted(const char* format, double a, double b) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b);
  return text;
}

}  // namespace

double BuildCost::totalPlants() const {
  return std::accumulate(plants.begin(), plants.end(), 0.0);
}

BuildCost estimateBuildCost(const SimulationDef& def, double width, double depth, double spacing) {
  BuildCost cost;
  cost.terrain_cells = (width / spacing + 1) * (depth / spacing + 1);
  cost.plants = expectedPlants(width, depth, def.surfaces);
  cost.plant_bodies = cost.plants[int(PlantKind::Tree)] + cost.plants[int(PlantKind::Rock)];
  for (const DebrisFieldDef& d : def.world.debris) cost.debris += d.count;
  for (const PropDef& p : def.props)
    if (p.breakable) cost.fragment_cells += kMostFragmentsPerProp;
  const double bodies = cost.debris + cost.fragment_cells + double(def.props.size());
  cost.terrain_seconds = cost.terrain_cells * kSecondsPerCell;
  cost.plant_seconds = cost.totalPlants() * kSecondsPerPlant + cost.plant_bodies * kSecondsPerBody;
  cost.body_seconds = bodies * kSecondsPerBody;
  cost.seconds = kBaseSeconds + cost.terrain_seconds + cost.plant_seconds + cost.body_seconds;
  cost.memory_mb =
      kBaseMb + (cost.terrain_cells * kBytesPerCell + cost.totalPlants() * kBytesPerPlant +
                 (cost.plant_bodies + bodies) * kBytesPerBody) /
                    (1 << 20);
  return cost;
}

BuildCost estimateBuildCost(const Scenario& scenario) {
  const TerrainDef& terrain = scenario.sim.world.terrain;
  const double spacing =
      terrain.heightmap_path ? terrain.heightmap_spacing : terrain.procedural.spacing;
  return estimateBuildCost(scenario.sim, scenario.terrain_extent.x(), scenario.terrain_extent.y(),
                           spacing);
}

std::vector<Error> buildCostErrors(const BuildCost& cost, const BuildLimits& limits) {
  std::vector<Error> errors;
  auto over = [&](double value, double limit, const char* field, const char* what) {
    if (value > limit)
      errors.push_back(Error{"", 0, 0, field,
                             formatted("about %.0f ", value, 0) + what +
                                 formatted(", more than the %.0f a scenario may have (about "
                                           "%.0f MB to build); lower it",
                                           limit, cost.memory_mb)});
  };
  over(cost.terrain_cells, limits.max_terrain_cells, "terrain", "terrain samples");
  over(cost.totalPlants(), limits.max_plants, "surfaces", "plants from the surface layers");
  over(cost.plant_bodies, limits.max_plant_bodies, "surfaces",
       "trees and rocks (each a collision body)");
  over(cost.debris + cost.fragment_cells, limits.max_bodies, "debris",
       "loose bodies (debris pieces and fragments)");
  return errors;
}

}  // namespace rcvsim
