#include "rcvsim/world/surface.h"

#include <algorithm>
#include <cmath>

#include "rcvsim/core/noise.h"

namespace rcvsim {

namespace {

// the seed of the zone fraying and of the colour variation: a property of the look, not of a run
constexpr uint64_t kGroundNoiseSeed = 0x6A09E667F3BCC909ull;
const Vec3 kSoil(0.45, 0.37, 0.26);

SurfaceLayer layer(GroundKind ground, double friction, Vec3 colour, Vec3 dust,
                   std::array<double, kPlantKinds> plants) {
  SurfaceLayer l;
  l.name = groundKindName(ground);
  l.ground = ground;
  l.friction = friction;
  l.colour = colour;
  l.dust_colour = dust;
  l.plants = plants;
  return l;
}

}  // namespace

SurfaceLayer defaultSurfaceLayer(GroundKind ground) {
  // plants per 100 m^2: grass tufts, bushes, trees, rocks
  switch (ground) {
    case GroundKind::Grass:
      return layer(ground, 0.7, {0.30, 0.42, 0.18}, {0.60, 0.55, 0.35}, {60, 0.8, 0.3, 0.2});
    case GroundKind::Dirt:
      return layer(ground, 0.75, kSoil, {0.55, 0.48, 0.38}, {15, 0.4, 0.1, 0.3});
    case GroundKind::Gravel:
      return layer(ground, 0.8, {0.50, 0.48, 0.44}, {0.55, 0.50, 0.42}, {4, 0, 0, 0.5});
    case GroundKind::Sand:
      return layer(ground, 0.6, {0.72, 0.64, 0.46}, {0.80, 0.70, 0.50}, {3, 0.2, 0, 0.2});
    case GroundKind::Concrete:
      return layer(ground, 0.9, {0.58, 0.57, 0.55}, {0.70, 0.68, 0.64}, {0, 0, 0, 0});
    case GroundKind::Asphalt:
      return layer(ground, 0.9, {0.22, 0.22, 0.23}, {0.35, 0.35, 0.35}, {0, 0, 0, 0});
  }
  return layer(ground, 0.75, kSoil, {0.55, 0.48, 0.38}, {0, 0, 0, 0});
}

bool groundSupports(GroundKind ground, PlantKind plant) {
  switch (ground) {
    case GroundKind::Grass:
    case GroundKind::Dirt:
      return true;
    case GroundKind::Gravel:  // weeds and stones, nothing rooted deeper
      return plant == PlantKind::Grass || plant == PlantKind::Rock;
    case GroundKind::Sand:  // dune grass and scrub, no trees
      return plant != PlantKind::Tree;
    case GroundKind::Concrete:
    case GroundKind::Asphalt:
      return false;
  }
  return false;
}

bool plantCollides(PlantKind plant) {
  return plant == PlantKind::Tree || plant == PlantKind::Rock;
}

const char* groundKindName(GroundKind ground) {
  static constexpr const char* kNames[] = {"grass", "dirt",     "gravel",
                                           "sand",  "concrete", "asphalt"};
  return kNames[static_cast<int>(ground)];
}

const char* plantKindName(PlantKind plant) {
  static constexpr const char* kNames[] = {"grass", "bushes", "trees", "rocks"};
  return kNames[static_cast<int>(plant)];
}

const SurfaceLayer* surfaceAt(const std::vector<SurfaceLayer>& layers, double x, double y) {
  const SurfaceLayer* base = nullptr;
  for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
    if (!it->zone) {
      if (!base) base = &*it;
      continue;
    }
    // up to 1.5 m either way (typically half a metre), a quarter of the radius on small zones
    const double fray =
        std::min(1.5, 0.25 * it->zone->radius) * fractalPerlin(x, y, 4.0, 2, kGroundNoiseSeed);
    if (std::hypot(x - it->zone->x, y - it->zone->y) <= it->zone->radius + fray) return &*it;
  }
  return base;
}

Vec3 groundColour(const std::vector<SurfaceLayer>& layers, double x, double y, double normal_z) {
  static const SurfaceLayer kGrassland = defaultSurfaceLayer(GroundKind::Grass);
  const SurfaceLayer* layer = surfaceAt(layers, x, y);
  if (!layer) layer = &kGrassland;
  Vec3 colour = layer->colour;
  // natural ground wears bare on slopes steeper than about 10 degrees
  const bool natural =
      layer->ground != GroundKind::Concrete && layer->ground != GroundKind::Asphalt;
  if (natural) colour += std::clamp((1.0 - normal_z) * 6.0, 0.0, 1.0) * (kSoil - colour);
  // patches of a few metres lighter and darker, and broad shifts of hue over tens of metres
  const double shade = 1.0 + 0.35 * fractalPerlin(x, y, 8.0, 4, kGroundNoiseSeed + 10);
  const double warm = 0.10 * fractalPerlin(x, y, 30.0, 2, kGroundNoiseSeed + 20);
  colour = colour.cwiseProduct(Vec3(1.0 + warm, 1.0, 1.0 - warm)) * shade;
  return colour.cwiseMax(0.0).cwiseMin(1.0);
}

}  // namespace rcvsim
