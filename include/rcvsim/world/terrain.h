// Terrain generators: procedural hills, flat and sloped test ground, PNG heightmaps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

/// Procedural terrain: fractal value noise, flattened into a level yard around the origin.
struct ProceduralTerrainDef {
  int columns = 257;           ///< samples along x
  int rows = 257;              ///< samples along y
  double spacing = 0.5;        ///< metres between samples
  double amplitude = 2.5;      ///< peak height of the hills (m)
  double feature_size = 40.0;  ///< wavelength of the largest hills (m)
  int octaves = 4;             ///< noise octaves
  double flat_radius = 35.0;   ///< radius of the level yard at the centre (m)
  uint64_t seed = 1;           ///< noise seed
};

/// Builds a heightfield from a procedural description; the same def gives the same heights.
Heightfield makeProceduralTerrain(const ProceduralTerrainDef& def);
/// Flat ground at height zero.
Heightfield makeFlatTerrain(int columns, int rows, double spacing);
/// Tilted plane rising along +x at `slope_deg`.
Heightfield makeSlopeTerrain(int columns, int rows, double spacing, double slope_deg);
/// Largest heightmap, in pixels along each side.
inline constexpr int kMaxHeightmapSide = 4097;
/// Largest heightmap file, in bytes.
inline constexpr size_t kMaxHeightmapFileBytes = size_t(64) << 20;

/// Loads a PNG heightmap, 8 or 16 bit grey (colour counts as its luminance), from 2 x 2 to
/// kMaxHeightmapSide pixels a side: black is `min_height`, white `max_height`. A file that is too
/// large, truncated or corrupt is an error naming it, found before its pixels are decoded where
/// the header shows it.
Result<Heightfield> loadHeightmapImage(const std::string& path, double spacing, double min_height,
                                       double max_height);

}  // namespace rcvsim
