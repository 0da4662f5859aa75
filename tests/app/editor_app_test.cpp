// `rcvsim --edit` as an instructor and CI run it: a headless picture of the editor, a file the
// loader refuses left as it was with the loader's words, and the flags it does not take.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "app_process.h"
#include "rcvsim/render/image.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using test::rcvsim;
using test::scratchFolder;

const std::string kSource = RCVSIM_SOURCE_DIR;

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(EditorApp, AHeadlessRunDrawsTheEditorAndSavesNothing) {
  const fs::path dir = scratchFolder("edit_headless");
  const test::AppRun run =
      rcvsim({"--edit", "drill.toml", "--headless", "--screenshot", "editor.png"}, dir);
  ASSERT_EQ(run.exit, 0) << run.output;
  EXPECT_NE(run.output.find("editor       drill.toml (new, not saved yet)"), std::string::npos)
      << run.output;
  // nothing was saved: a headless run only looks
  EXPECT_FALSE(fs::exists(dir / "drill.toml"));
  Result<Image> picture = readPng((dir / "editor.png").string());
  ASSERT_TRUE(picture) << picture.describeErrors();
  EXPECT_EQ(picture->width, 1280);
  // the panels at the sides and the yard's green ground between them
  const auto at = [&](int x, int y) {
    const uint8_t* p = &picture->rgba[size_t(y * picture->width + x) * 4];
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const std::array<int, 3> panel = at(100, 600), ground = at(640, 600);
  EXPECT_LT(panel[0] + panel[1] + panel[2], 150) << "no dark scene panel on the left";
  EXPECT_GT(ground[1], ground[0]) << "no green ground in the middle";
  EXPECT_GT(ground[1], ground[2]);
}

TEST(EditorApp, AFileTheLoaderRefusesIsNotOpenedAndStaysAsItWas) {
  const fs::path dir = scratchFolder("edit_broken");
  const std::string broken = "name = \"Broken\"\n[[props]]\nname = \"a\"\nkind = \"barel\"\n";
  std::ofstream(dir / "broken.toml") << broken;
  const test::AppRun run = rcvsim({"--edit", "broken.toml", "--headless"}, dir);
  EXPECT_EQ(run.exit, 2) << run.output;
  EXPECT_NE(run.output.find("broken.toml:4:8: props[0].kind:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("barrel"), std::string::npos) << "no suggestion: " << run.output;
  EXPECT_EQ(readAll(dir / "broken.toml"), broken);
}

TEST(EditorApp, FlagsThatDoNotGoWithTheEditorAreRefused) {
  const fs::path dir = scratchFolder("edit_flags");
  std::ofstream(dir / "drill.toml") << "name = \"Drill\"\n";
  const test::AppRun from = rcvsim({"--edit", "drill.toml", "--from", "yard", "--headless"}, dir);
  EXPECT_EQ(from.exit, 2);
  EXPECT_NE(from.output.find("--from: "), std::string::npos) << from.output;
  const test::AppRun scenario =
      rcvsim({"--edit", "drill.toml", "--scenario", "drill.toml", "--headless"}, dir);
  EXPECT_EQ(scenario.exit, 2);
  EXPECT_NE(scenario.output.find("--scenario: cannot be combined with --edit"), std::string::npos)
      << scenario.output;
  const test::AppRun alone = rcvsim({"--from", "yard"}, dir);
  EXPECT_EQ(alone.exit, 2);
  EXPECT_NE(alone.output.find("--from: names what a new scenario starts from"), std::string::npos)
      << alone.output;
}

TEST(EditorApp, ANewScenarioCopiedFromALaneBringsItsHeightmap) {
  const fs::path dir = scratchFolder("edit_from_lane");
  const std::string lane = kSource + "/scenarios/proving_ground/side_slope_20.toml";
  const test::AppRun run =
      rcvsim({"--edit", "slope.toml", "--from", lane, "--headless", "--screenshot", "s.png"}, dir);
  ASSERT_EQ(run.exit, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir / "side_slope_20.png"));
}

}  // namespace
}  // namespace rcvsim
