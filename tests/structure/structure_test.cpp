// The architecture rules on the real tree, and on planted trees under testdata/ that break each
// rule at known places, so a checker that finds nothing cannot pass for a clean tree.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "structure_check.h"

namespace rcvsim::structure {
namespace {

const std::filesystem::path kSourceDir = RCVSIM_SOURCE_DIR;
const std::filesystem::path kTestData = RCVSIM_STRUCTURE_TESTDATA;

// every violation as "path:line: message", one a line, for the failure output
std::string listing(const std::vector<Violation>& violations) {
  std::string out = std::to_string(violations.size()) + " violation(s):\n";
  for (const Violation& violation : violations) out += violation.describe() + "\n";
  return out;
}

// "path:line" of each violation: what the planted trees pin down exactly
std::vector<std::string> locations(const std::vector<Violation>& violations) {
  std::vector<std::string> out;
  for (const Violation& violation : violations) {
    out.push_back(violation.file + ":" + std::to_string(violation.line));
  }
  return out;
}

// an empty scan of a wrong root would pass, so the real tests first make sure it is the tree
bool isSourceTree(const std::filesystem::path& root) {
  return std::filesystem::is_directory(root / "src") &&
         std::filesystem::is_directory(root / "include" / "rcvsim");
}

TEST(IncludeDirection, RealTreeIncludesOnlyAllowedModules) {
  ASSERT_TRUE(isSourceTree(kSourceDir)) << kSourceDir;
  const std::vector<Violation> violations = checkIncludeDirection(kSourceDir);
  EXPECT_TRUE(violations.empty()) << listing(violations);
}

TEST(IncludeDirection, FindsThePlantedViolations) {
  // clean: src/render/clean.cpp (includes in comments and a raw string, the vehicle_settings.h
  // exception), src/app/main.cpp (anything) and include/rcvsim/sim/clean.h
  const std::vector<Violation> violations = checkIncludeDirection(kTestData / "include_direction");
  EXPECT_EQ(locations(violations), (std::vector<std::string>{
                                       "include/rcvsim/core/bad.h:5",
                                       "src/physics/bad.cpp:3",
                                       "src/render/bad.cpp:7",
                                       "src/render/bad.cpp:8",
                                       "src/render/bad.cpp:14",
                                   }))
      << listing(violations);
  ASSERT_EQ(violations.size(), 5u);
  EXPECT_EQ(violations[2].message,
            "render may not include rcvsim/physics/physics_world.h (allowed: core, world, hud, "
            "render, vehicle/vehicle_settings.h)");
}

TEST(ThirdPartyHeaders, RealTreeKeepsLibrariesInTheirModules) {
  ASSERT_TRUE(isSourceTree(kSourceDir)) << kSourceDir;
  const std::vector<Violation> violations = checkThirdPartyHeaders(kSourceDir);
  EXPECT_TRUE(violations.empty()) << listing(violations);
}

TEST(ThirdPartyHeaders, FindsThePlantedViolations) {
  // clean: each library in a module that may use it, a quoted local "bt_helpers.h", <bitset>,
  // and library includes inside comments
  const std::vector<Violation> violations = checkThirdPartyHeaders(kTestData / "third_party");
  EXPECT_EQ(locations(violations), (std::vector<std::string>{
                                       "include/rcvsim/core/bad.h:4",
                                       "include/rcvsim/render/bad.h:6",
                                       "src/audio/bad.cpp:3",
                                       "src/audio/bad.cpp:4",
                                       "src/render/bad.cpp:2",
                                       "src/render/bad.cpp:3",
                                       "src/world/bad.cpp:2",
                                       "src/world/bad.cpp:3",
                                       "src/world/bad.cpp:4",
                                       "src/world/bad.cpp:5",
                                       "src/world/bad.cpp:6",
                                   }))
      << listing(violations);
  ASSERT_FALSE(violations.empty());
  EXPECT_EQ(violations[0].message,
            "public header may not include <btBulletDynamicsCommon.h> (Bullet); keep it in src/");
}

TEST(UniqueHeaderNames, RealTreeHasNoTwoHeadersOfOneName) {
  ASSERT_TRUE(isSourceTree(kSourceDir)) << kSourceDir;
  const std::vector<Violation> violations = checkUniqueHeaderNames(kSourceDir);
  EXPECT_TRUE(violations.empty()) << listing(violations);
}

TEST(UniqueHeaderNames, FindsThePlantedCollisions) {
  // clean: src/render/dust.cpp and src/sim/dust.cpp (sources may share names), unique.h, math.h
  const std::vector<Violation> violations = checkUniqueHeaderNames(kTestData / "header_names");
  EXPECT_EQ(locations(violations), (std::vector<std::string>{
                                       "include/rcvsim/world/vegetation.h:1",
                                       "src/render/dust.h:1",
                                       "src/render/vegetation.h:1",
                                       "src/sim/dust.h:1",
                                   }))
      << listing(violations);
  ASSERT_EQ(violations.size(), 4u);
  EXPECT_EQ(violations[1].message, "header name dust.h is also used by src/sim/dust.h");
}

TEST(CmakeTargets, RealTreeExportsNoSrcFolderAndLinksOnlyAllowedTargets) {
  ASSERT_TRUE(isSourceTree(kSourceDir)) << kSourceDir;
  const std::vector<Violation> violations = checkCmakeTargets(kSourceDir);
  EXPECT_TRUE(violations.empty()) << listing(violations);
}

TEST(CmakeTargets, FindsThePlantedViolations) {
  // clean: hud, vehicle and app (PRIVATE src folders, rcvsim_toml from core, a command in upper
  // case, links in a bracket comment), and in render the commented-out link and the link to
  // rcvsim_vehicle_settings, built from vehicle_settings.cpp alone
  const std::vector<Violation> violations = checkCmakeTargets(kTestData / "cmake");
  EXPECT_EQ(locations(violations), (std::vector<std::string>{
                                       "src/core/CMakeLists.txt:7",
                                       "src/physics/CMakeLists.txt:5",
                                       "src/render/CMakeLists.txt:6",
                                       "src/render/CMakeLists.txt:7",
                                       "src/render/CMakeLists.txt:8",
                                       "src/render/CMakeLists.txt:11",
                                       "src/world/CMakeLists.txt:6",
                                       "src/world/CMakeLists.txt:7",
                                       "src/world/CMakeLists.txt:8",
                                   }))
      << listing(violations);
  ASSERT_EQ(violations.size(), 9u);
  EXPECT_EQ(violations[0].message,
            "rcvsim_toml exports the src folder src/core (PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}); "
            "public headers belong under include/rcvsim/");
  EXPECT_EQ(violations[2].message,
            "rcvsim_render (render) may not link rcvsim_physics (physics; allowed: core, world, "
            "hud, render, a target of vehicle/vehicle_settings.cpp alone)");
}

TEST(FunctionLength, RealTreeHasNoFunctionOverTheLimit) {
  ASSERT_TRUE(isSourceTree(kSourceDir)) << kSourceDir;
  const std::vector<Violation> violations = checkFunctionLength(kSourceDir);
  EXPECT_TRUE(violations.empty()) << listing(violations);
}

TEST(FunctionLength, FindsThePlantedLongFunctions) {
  // clean: src/sim/clean.cpp holds an 80- and a 79-line function, a lambda inside a function,
  // braces in literals, comments and a macro, a long struct, enum, aggregate and extern "C"
  // block, and a constructor with an initialiser list
  const std::vector<Violation> violations = checkFunctionLength(kTestData / "function_length");
  EXPECT_EQ(locations(violations), (std::vector<std::string>{
                                       "src/render/bad.h:11",
                                       "src/sim/bad.cpp:8",
                                       "src/sim/bad.cpp:110",
                                   }))
      << listing(violations);
  ASSERT_EQ(violations.size(), 3u);
  EXPECT_EQ(violations[1].message, "function longFunction is 90 lines long (at most 80)");
  EXPECT_EQ(violations[2].message, "function Mixer::Mixer is 81 lines long (at most 80)");
}

}  // namespace
}  // namespace rcvsim::structure
