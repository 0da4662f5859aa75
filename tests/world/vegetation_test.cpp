// Surface layers, ground colour and procedural vegetation (src/world), and the noise under them.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "rcvsim/core/noise.h"
#include "rcvsim/world/surface.h"
#include "rcvsim/world/terrain.h"
#include "rcvsim/world/vegetation.h"

namespace rcvsim {
namespace {

TEST(Noise, PerlinIsZeroOnTheLatticeBoundedSmoothAndSeeded) {
  double low = 0, high = 0, largest_step = 0, seed_difference = 0;
  for (int i = 0; i < 4000; ++i) {
    const double x = i * 0.0137 - 20.0, y = std::sin(i * 0.01) * 13.0;
    const double n = perlinNoise(x, y, 3);
    low = std::min(low, n);
    high = std::max(high, n);
    largest_step = std::max(largest_step, std::abs(perlinNoise(x + 1e-3, y, 3) - n));
    seed_difference += std::abs(perlinNoise(x, y, 4) - n);
  }
  EXPECT_EQ(perlinNoise(5.0, -7.0, 3), 0.0);
  EXPECT_EQ(perlinNoise(2.3, 4.1, 3), perlinNoise(2.3, 4.1, 3));
  EXPECT_GE(low, -1.05);
  EXPECT_LE(high, 1.05);
  EXPECT_LT(low, -0.4);  // it does swing both ways
  EXPECT_GT(high, 0.4);
  EXPECT_LT(largest_step, 0.01);  // continuous: a millimetre moves it little
  EXPECT_GT(seed_difference / 4000, 0.1);
}

SurfaceLayer layerOf(GroundKind ground, const char* name, std::optional<Zone> zone = {}) {
  SurfaceLayer l = defaultSurfaceLayer(ground);
  l.name = name;
  l.zone = zone;
  return l;
}

TEST(Surface, TheLastLayerThatCoversAPointWins) {
  const std::vector<SurfaceLayer> layers = {layerOf(GroundKind::Grass, "grass"),
                                            layerOf(GroundKind::Concrete, "pad", Zone{0, 0, 2}),
                                            layerOf(GroundKind::Sand, "spot", Zone{1, 0, 0.5})};
  EXPECT_EQ(surfaceAt(layers, 10, 10)->name, "grass");
  EXPECT_EQ(surfaceAt(layers, -1, 0)->name, "pad");
  EXPECT_EQ(surfaceAt(layers, 1.2, 0)->name, "spot");
  EXPECT_EQ(surfaceAt({}, 0, 0), nullptr);
  EXPECT_EQ(surfaceAt({layerOf(GroundKind::Sand, "spot", Zone{1, 0, 0.5})}, 9, 9), nullptr);
}

TEST(Surface, ZoneEdgesAreFrayedByAtMostOneAndAHalfMetres) {
  const std::vector<SurfaceLayer> layers = {layerOf(GroundKind::Grass, "grass"),
                                            layerOf(GroundKind::Gravel, "yard", Zone{0, 0, 20})};
  int inside_past_radius = 0, outside_within_radius = 0;
  for (int i = 0; i < 720; ++i) {
    const double a = i * M_PI / 360;
    for (double r : {18.4, 19.5, 20.5, 21.6}) {
      const bool yard = surfaceAt(layers, r * std::cos(a), r * std::sin(a))->name == "yard";
      if (r < 19.0) {
        EXPECT_TRUE(yard) << r << " at " << a;
      }
      if (r > 21.0) {
        EXPECT_FALSE(yard) << r << " at " << a;
      }
      if (r == 20.5 && yard) ++inside_past_radius;
      if (r == 19.5 && !yard) ++outside_within_radius;
    }
  }
  // a ragged edge, not a circle: both ways at some angles
  EXPECT_GT(inside_past_radius, 20);
  EXPECT_GT(outside_within_radius, 20);
}

TEST(Surface, GroundColourFollowsTheLayerVariesInPatchesAndWearsOnSlopes) {
  const std::vector<SurfaceLayer> layers = {layerOf(GroundKind::Grass, "grass"),
                                            layerOf(GroundKind::Asphalt, "road", Zone{0, 0, 10})};
  const Vec3 road = groundColour(layers, 0, 0, 1.0), grass = groundColour(layers, 40, 40, 1.0);
  EXPECT_LT(road.maxCoeff(), 0.35);
  EXPECT_GT(grass.y(), grass.x());  // green
  EXPECT_GT(grass.y(), grass.z());
  // the grass is not one flat colour
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < 400; ++i) {
    const double g = groundColour(layers, 30 + i * 0.25, 40, 1.0).y();
    sum += g, sum_sq += g * g;
  }
  const double mean = sum / 400, spread = std::sqrt(sum_sq / 400 - mean * mean);
  EXPECT_GT(spread / mean, 0.04);
  // a 30 degree grass slope is bare soil; the asphalt stays asphalt
  const Vec3 slope = groundColour(layers, 40, 40, std::cos(30 * M_PI / 180));
  EXPECT_GT(slope.x(), slope.y() * 1.05);
  EXPECT_LT((groundColour(layers, 0, 0, std::cos(30 * M_PI / 180)) - road).norm(), 1e-9);
}

TEST(Surface, OnlyNaturalGroundSupportsPlants) {
  for (int k = 0; k < kPlantKinds; ++k) {
    const auto plant = static_cast<PlantKind>(k);
    EXPECT_TRUE(groundSupports(GroundKind::Grass, plant));
    EXPECT_FALSE(groundSupports(GroundKind::Concrete, plant));
    EXPECT_FALSE(groundSupports(GroundKind::Asphalt, plant));
  }
  EXPECT_FALSE(groundSupports(GroundKind::Gravel, PlantKind::Tree));
  EXPECT_FALSE(groundSupports(GroundKind::Sand, PlantKind::Tree));
  // and every default density respects that
  for (GroundKind g : {GroundKind::Grass, GroundKind::Dirt, GroundKind::Gravel, GroundKind::Sand,
                       GroundKind::Concrete, GroundKind::Asphalt})
    for (int k = 0; k < kPlantKinds; ++k) {
      if (!groundSupports(g, static_cast<PlantKind>(k))) {
        EXPECT_EQ(defaultSurfaceLayer(g).plants[k], 0.0) << groundKindName(g);
      }
    }
}

Heightfield flat() {
  return makeFlatTerrain(161, 161, 0.5);
}

// grassland with a gravel patch and a concrete pad, every kind asked for on every layer (the
// loader refuses that; the placement must not rely on it)
std::vector<SurfaceLayer> mixedGround() {
  std::vector<SurfaceLayer> layers = {layerOf(GroundKind::Grass, "grass"),
                                      layerOf(GroundKind::Gravel, "gravel", Zone{20, 20, 12}),
                                      layerOf(GroundKind::Concrete, "pad", Zone{-15, -10, 14})};
  for (SurfaceLayer& l : layers) l.plants = {40, 2, 2, 2};
  return layers;
}

TEST(Vegetation, PlantsStandOnlyOnLayersThatAllowThem) {
  const std::vector<SurfaceLayer> layers = mixedGround();
  const std::vector<Plant> plants = placeVegetation(flat(), layers, {}, 11);
  std::map<std::pair<std::string, int>, int> counts;
  for (const Plant& p : plants) {
    const SurfaceLayer* layer = surfaceAt(layers, p.position.x(), p.position.y());
    ASSERT_NE(layer, nullptr);
    EXPECT_TRUE(groundSupports(layer->ground, p.kind))
        << plantKindName(p.kind) << " on " << layer->name << " at " << p.position.transpose();
    EXPECT_EQ(p.position.z(), 0.0);
    ++counts[{layer->name, int(p.kind)}];
  }
  EXPECT_EQ(counts.count({"pad", int(PlantKind::Grass)}), 0u);
  EXPECT_EQ(counts.count({"gravel", int(PlantKind::Tree)}), 0u);
  EXPECT_GT((counts[{"gravel", int(PlantKind::Rock)}]), 0);
  EXPECT_GT((counts[{"gravel", int(PlantKind::Grass)}]), 0);
  // about the asked density: 2 trees per 100 m^2 over the grass (6400 m^2 less the patches)
  const double grass_area = 80.0 * 80.0 - M_PI * (12.0 * 12.0 + 14.0 * 14.0);
  const double trees = counts[{"grass", int(PlantKind::Tree)}];
  EXPECT_GT(trees, 0.6 * 2 * grass_area / 100);
  EXPECT_LT(trees, 1.4 * 2 * grass_area / 100);
}

TEST(Vegetation, KeepOutsAndSeedsAreHonoured) {
  const std::vector<SurfaceLayer> layers = mixedGround();
  const std::vector<KeepOut> keep_out = {{{0, 0, 8}, false}, {{25, -25, 6}, true}};
  const std::vector<Plant> a = placeVegetation(flat(), layers, keep_out, 5);
  int grass_in_clearing = 0;
  for (const Plant& p : a) {
    const double to_clearing = p.position.head<2>().norm();
    const double to_block = (p.position.head<2>() - Eigen::Vector2d(25, -25)).norm();
    EXPECT_GT(to_block, 6.0) << plantKindName(p.kind);
    if (plantCollides(p.kind)) {
      EXPECT_GT(to_clearing, 8.0) << plantKindName(p.kind);
    }
    if (p.kind == PlantKind::Grass && to_clearing < 8.0) ++grass_in_clearing;
  }
  EXPECT_GT(grass_in_clearing, 0);  // a trees-and-rocks keep-out lets grass grow
  const std::vector<Plant> again = placeVegetation(flat(), layers, keep_out, 5);
  ASSERT_EQ(a.size(), again.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position, again[i].position);
  const std::vector<Plant> other = placeVegetation(flat(), layers, keep_out, 6);
  EXPECT_TRUE(other.size() != a.size() || other.front().position != a.front().position);
}

TEST(Vegetation, AHugeAskIsThinnedNotHung) {
  // 20 km square at the loader's largest density: 2 billion tufts asked for
  const Heightfield huge = makeFlatTerrain(2049, 2049, 10.0);
  SurfaceLayer grass = layerOf(GroundKind::Grass, "grass");
  grass.plants = {500, 0, 0, 0};
  const std::vector<Plant> plants = placeVegetation(huge, {grass}, {}, 1);
  EXPECT_GT(plants.size(), 100000u);
  EXPECT_LE(plants.size(), 1000000u);
}

}  // namespace
}  // namespace rcvsim
