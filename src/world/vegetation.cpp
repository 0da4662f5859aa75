#include "rcvsim/world/vegetation.h"

#include <algorithm>
#include <cmath>

#include "rcvsim/core/noise.h"
#include "rcvsim/core/random.h"

namespace rcvsim {

namespace {

struct KindRules {
  double min_scale, max_scale;  // size range relative to the model
  double max_slope_deg;         // steeper ground stays bare
  double clump_size;            // metres between clumps (noise wavelength)
};

// grass, bushes, trees, rocks
constexpr KindRules kRules[kPlantKinds] = {
    {0.8, 1.6, 35.0, 6.0}, {0.6, 1.2, 30.0, 14.0}, {0.7, 1.2, 25.0, 25.0}, {0.4, 1.1, 60.0, 10.0}};

constexpr double kMaxCandidates = 1e6;  // per kind

// one candidate per cell at twice the densest layer's density, at most kMaxCandidates of them
double candidateCell(double area, double densest) {
  return std::max(10.0 / std::sqrt(2.0 * densest), std::sqrt(area / kMaxCandidates));
}

double densestSupporting(const std::vector<SurfaceLayer>& layers, int kind) {
  double densest = 0.0;
  for (const SurfaceLayer& l : layers)
    if (groundSupports(l.ground, PlantKind(kind))) densest = std::max(densest, l.plants[kind]);
  return densest;
}

double slopeDeg(const Heightfield& terrain, double x, double y) {
  const double h = terrain.spacing;
  const double dx = terrain.heightAt(x + h, y) - terrain.heightAt(x - h, y);
  const double dy = terrain.heightAt(x, y + h) - terrain.heightAt(x, y - h);
  return std::atan(std::hypot(dx, dy) / (2 * h)) * 180.0 / M_PI;
}

bool keptOut(const std::vector<KeepOut>& keep_out, PlantKind kind, double x, double y) {
  for (const KeepOut& k : keep_out)
    if ((k.all_plants || plantCollides(kind)) &&
        std::hypot(x - k.zone.x, y - k.zone.y) <= k.zone.radius)
      return true;
  return false;
}

}  // namespace

std::array<double, kPlantKinds> expectedPlants(double width, double depth,
                                               const std::vector<SurfaceLayer>& layers) {
  std::array<double, kPlantKinds> expected{};
  const double area = width * depth;
  for (int k = 0; k < kPlantKinds; ++k) {
    const double densest = densestSupporting(layers, k);
    if (densest <= 0.0 || area <= 0.0) continue;
    const double cell = candidateCell(area, densest), candidates = area / (cell * cell);
    // each layer's share of the candidates, each kept with half its density over the densest
    for (const SurfaceLayer& l : layers) {
      if (!groundSupports(l.ground, PlantKind(k))) continue;
      const double covered = l.zone ? std::min(area, M_PI * l.zone->radius * l.zone->radius) : area;
      expected[k] += candidates * covered / area * 0.5 * l.plants[k] / densest;
    }
  }
  return expected;
}

std::vector<Plant> placeVegetation(const Heightfield& terrain,
                                   const std::vector<SurfaceLayer>& layers,
                                   const std::vector<KeepOut>& keep_out, uint64_t seed) {
  std::vector<Plant> plants;
  for (int k = 0; k < kPlantKinds; ++k) {
    const auto kind = static_cast<PlantKind>(k);
    const double densest = densestSupporting(layers, k);
    if (densest <= 0.0) continue;
    const KindRules& rules = kRules[k];
    // one candidate per cell at twice the densest layer's density; a candidate stays with a
    // probability of its layer's share times a clumping factor that averages 1
    // on a huge terrain the candidates are capped (and the plants thinned) so a scenario cannot
    // ask for billions
    const double cell = candidateCell(terrain.width() * terrain.depth(), densest);
    const int nx = int(terrain.width() / cell), ny = int(terrain.depth() / cell);
    SplitMix64 rng(seed ^ (0xC2B2AE3D27D4EB4Full * uint64_t(k + 1)));
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // every draw is made whatever happens to the candidate, so one layer's change moves
        // no plant elsewhere
        const double x = terrain.minX() + (i + 0.15 + 0.7 * rng.uniform()) * cell;
        const double y = terrain.minY() + (j + 0.15 + 0.7 * rng.uniform()) * cell;
        const double keep = rng.uniform(), yaw = rng.uniform(0, 2 * M_PI), size = rng.uniform();
        const SurfaceLayer* layer = surfaceAt(layers, x, y);
        if (!layer || !groundSupports(layer->ground, kind)) continue;
        const double clump = std::clamp(
            1.0 + 1.5 * fractalPerlin(x, y, rules.clump_size, 2, seed + uint64_t(k)), 0.0, 2.0);
        if (keep >= 0.5 * layer->plants[k] / densest * clump) continue;
        if (keptOut(keep_out, kind, x, y) || slopeDeg(terrain, x, y) > rules.max_slope_deg)
          continue;
        plants.push_back({kind, Vec3(x, y, terrain.heightAt(x, y)), yaw,
                          rules.min_scale + size * (rules.max_scale - rules.min_scale)});
      }
  }
  return plants;
}

}  // namespace rcvsim
