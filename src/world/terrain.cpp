#include "rcvsim/world/terrain.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "rcvsim/core/noise.h"
#include "rcvsim/core/png.h"

namespace rcvsim {

namespace {

// integer hash to [0, 1): deterministic on every platform, unlike std::hash or rand()
double latticeValue(int64_t x, int64_t y, uint64_t seed) {
  return static_cast<double>(latticeHash(x, y, seed) >> 11) * 0x1.0p-53;
}

double smoothstep(double t) {
  return t * t * (3.0 - 2.0 * t);
}

double valueNoise(double x, double y, uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const double tx = smoothstep(x - fx), ty = smoothstep(y - fy);
  const double a = latticeValue(ix, iy, seed), b = latticeValue(ix + 1, iy, seed);
  const double c = latticeValue(ix, iy + 1, seed), d = latticeValue(ix + 1, iy + 1, seed);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

Heightfield makeGrid(int columns, int rows, double spacing) {
  Heightfield field;
  field.columns = columns;
  field.rows = rows;
  field.spacing = spacing;
  field.heights.assign(size_t(columns) * rows, 0.0);
  return field;
}

}  // namespace

Heightfield makeProceduralTerrain(const ProceduralTerrainDef& def) {
  Heightfield field = makeGrid(def.columns, def.rows, def.spacing);
  for (int r = 0; r < def.rows; ++r) {
    for (int c = 0; c < def.columns; ++c) {
      const double x = field.minX() + c * def.spacing, y = field.minY() + r * def.spacing;
      double sum = 0, amplitude = 1, norm = 0, frequency = 1.0 / def.feature_size;
      for (int o = 0; o < def.octaves; ++o) {
        sum += amplitude * valueNoise(x * frequency, y * frequency, def.seed + o);
        norm += amplitude;
        amplitude *= 0.5;
        frequency *= 2.0;
      }
      // the yard in the middle is level; hills rise smoothly over 15 m beyond it
      const double distance = std::hypot(x, y);
      const double rise = smoothstep(std::clamp((distance - def.flat_radius) / 15.0, 0.0, 1.0));
      field.heights[size_t(r) * def.columns + c] = def.amplitude * rise * (sum / norm);
    }
  }
  return field;
}

Heightfield makeFlatTerrain(int columns, int rows, double spacing) {
  return makeGrid(columns, rows, spacing);
}

Heightfield makeSlopeTerrain(int columns, int rows, double spacing, double slope_deg) {
  Heightfield field = makeGrid(columns, rows, spacing);
  const double gradient = std::tan(slope_deg * M_PI / 180.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      field.heights[size_t(r) * columns + c] = (field.minX() + c * spacing) * gradient;
  return field;
}

Result<Heightfield> loadHeightmapImage(const std::string& path, double spacing, double min_height,
                                       double max_height) {
  Result<PngPixels> png = readPngPixels(
      path, {"heightmap", 2, kMaxHeightmapSide, kMaxHeightmapFileBytes}, PngLayout::Grey16);
  if (!png) return png.errors();
  const int width = png->width, height = png->height;
  Heightfield field = makeGrid(width, height, spacing);
  // image rows run top to bottom (north to south); the grid's rows run south to north
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c)
      field.heights[size_t(r) * width + c] =
          min_height +
          (max_height - min_height) * png->grey16[size_t(height - 1 - r) * width + c] / 65535.0;
  return field;
}

}  // namespace rcvsim
