#include <gtest/gtest.h>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <fstream>

#include "rcvsim/world/terrain.h"
#include "rcvsim/world/world_def.h"

namespace rcvsim {
namespace {

TEST(Terrain, ProceduralIsDeterministicAndLevelInTheYard) {
  ProceduralTerrainDef def;
  const Heightfield a = makeProceduralTerrain(def), b = makeProceduralTerrain(def);
  EXPECT_EQ(a.heights, b.heights);
  EXPECT_EQ(a.heightAt(0, 0), 0.0);
  auto [lo, hi] = a.range();
  EXPECT_GT(hi - lo, 0.5) << "hills beyond the yard";
  def.seed = 2;
  EXPECT_NE(makeProceduralTerrain(def).heights, a.heights);
}

TEST(Terrain, HeightmapImageLoadsRowsSouthToNorth) {
  // 3x2 image: top row (north) white, bottom row black
  const unsigned char pixels[] = {255, 255, 255, 0, 0, 0};
  const std::string path = testing::TempDir() + "/hm.png";
  ASSERT_TRUE(stbi_write_png(path.c_str(), 3, 2, 1, pixels, 3));
  Result<Heightfield> field = loadHeightmapImage(path, 1.0, -1.0, 3.0);
  ASSERT_TRUE(field.ok()) << field.describeErrors();
  EXPECT_EQ(field->columns, 3);
  EXPECT_EQ(field->rows, 2);
  EXPECT_DOUBLE_EQ(field->at(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(field->at(0, 1), 3.0);
  EXPECT_DOUBLE_EQ(field->heightAt(0, 0), 1.0);
}

TEST(Terrain, BadHeightmapIsAnErrorNamingTheFile) {
  const std::string path = testing::TempDir() + "/broken.png";
  std::ofstream(path) << "not a png";
  Result<Heightfield> field = loadHeightmapImage(path, 1.0, 0, 1);
  ASSERT_FALSE(field.ok());
  EXPECT_EQ(field.errors()[0].file, path);
  TerrainDef def;
  def.heightmap_path = testing::TempDir() + "/missing.png";
  EXPECT_FALSE(buildTerrain(def).ok());
}

}  // namespace
}  // namespace rcvsim
