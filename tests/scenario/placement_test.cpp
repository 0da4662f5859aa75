// Where a scenario puts things, checked once the file is read: on the terrain, above the
// ground, and nothing standing inside anything else; each error at its entry's line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "errors.h"
#include "rcvsim/scenario/scenario.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using test::errorOn;

const std::string kSource = RCVSIM_SOURCE_DIR;
const std::string kAssets = kSource + "/assets";

Result<Scenario> parse(const std::string& text) {
  return parseScenario("name = \"placement\"\n" + text, "place.toml", kSource, kAssets);
}

TEST(Placement, ASpawnInsideAWallIsAnErrorAtTheSpawn) {
  const Result<Scenario> r =
      parse("[spawn]\nx = 0.0\n\n[[props]]\nname = \"wall\"\nkind = \"wall\"\nx = 0.5\ny = 0.0\n");
  ASSERT_FALSE(r.ok());
  const Error& e = errorOn(r, "spawn");
  EXPECT_EQ(e.line, 2);  // the [spawn] table
  EXPECT_NE(e.message.find("stands inside prop \"wall\""), std::string::npos) << e.message;
}

TEST(Placement, APropInsideAnObstacleOrAnotherPropIsAnErrorAtTheProp) {
  const Result<Scenario> r = parse(
      "[spawn]\nx = -20.0\n\n"
      "[[obstacles]]\nkind = \"block\"\nx = 10.0\ny = 0.0\nsize = [2.0, 2.0, 1.0]\n\n"
      "[[props]]\nname = \"inside\"\nkind = \"crate\"\nx = 10.5\ny = 0.5\n\n"
      "[[props]]\nname = \"on_top\"\nkind = \"crate\"\nx = 10.0\ny = 0.0\nz = 1.0\n\n"
      "[[props]]\nname = \"beside\"\nkind = \"crate\"\nx = 12.6\ny = 0.0\n");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.errors().size(), 1u) << r.describeErrors();  // stacked and side by side are fine
  EXPECT_EQ(r.errors()[0].field, "props[0]");
  EXPECT_EQ(r.errors()[0].line, 11);  // its [[props]] header
  EXPECT_NE(r.errors()[0].message.find("the block at (10, 0)"), std::string::npos);
}

TEST(Placement, AZoneOrAPropOffTheTerrainOrUnderItIsAnError) {
  const Result<Scenario> r = parse(
      "[[props]]\nname = \"far\"\nkind = \"crate\"\nx = 4000.0\ny = 4000.0\n\n"
      "[[props]]\nname = \"buried\"\nkind = \"crate\"\nx = 10.0\ny = 10.0\nz = -3.0\n\n"
      "[[objectives]]\nkind = \"reach_zone\"\nzone = { x = 4000, y = 4000, radius = 3 }\n");
  ASSERT_FALSE(r.ok());
  const Error& far = errorOn(r, "props[0]");
  EXPECT_NE(far.message.find("off the 128 x 128 m terrain"), std::string::npos);
  const Error& buried = errorOn(r, "props[1]");
  EXPECT_NE(buried.message.find("under the ground"), std::string::npos);
  const Error& zone = errorOn(r, "objectives[0].zone");
  EXPECT_EQ(zone.line, 15);
}

TEST(Placement, AHeightmapTerrainHasItsSizeFromTheImage) {
  // a 3 x 3 image at 0.5 m: 1 x 1 m of ground
  const fs::path dir = fs::path(testing::TempDir()) / "rcvsim_placement_heightmap";
  fs::create_directories(dir);
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x03, 0x08, 0x00, 0x00, 0x00,
      0x00, 0x73, 0x43, 0xea, 0x63, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x63, 0x60, 0x40, 0x00, 0x00, 0x00, 0x0c, 0x00, 0x01, 0x7c, 0x4c, 0x44, 0xc2,
      0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  std::ofstream(dir / "tiny.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(png), sizeof png);
  const Result<Scenario> r =
      parseScenario("name = \"hm\"\n[terrain]\nheightmap = \"tiny.png\"\n[spawn]\nx = 4000.0\n",
                    (dir / "hm.toml").string(), dir.string(), kAssets);
  ASSERT_FALSE(r.ok());
  const Error& spawn = errorOn(r, "spawn");
  EXPECT_NE(spawn.message.find("1 x 1 m terrain"), std::string::npos) << spawn.message;
}

TEST(Placement, EveryShippedScenarioPlacesItsThingsWell) {
  for (const char* name :
       {"training_yard", "rubble_field", "breach", "tow_and_recover", "casualty_evacuation"}) {
    const Result<Scenario> r = loadScenario(kSource + "/scenarios/" + name + ".toml", kAssets);
    EXPECT_TRUE(r.ok()) << r.describeErrors();
  }
}

TEST(AssetPaths, ALinkThatLeadsOutOfTheFoldersIsRefused) {
  const fs::path dir = fs::path(testing::TempDir()) / "rcvsim_link_escape";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink("/etc/passwd", dir / "evil.gltf");
  const Result<Scenario> r = parseScenario(
      "name = \"evil\"\n[[props]]\nname = \"p\"\nkind = \"crate\"\nmesh = \"evil.gltf\"\n",
      (dir / "evil.toml").string(), dir.string(), kAssets);
  ASSERT_FALSE(r.ok());
  const Error& e = errorOn(r, "props[0].mesh");
  EXPECT_NE(e.message.find("is a link to `/etc/passwd`"), std::string::npos) << e.message;
}

}  // namespace
}  // namespace rcvsim
