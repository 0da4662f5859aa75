// The proving ground's lanes (scenarios/proving_ground): each is what rcvsim-lanegen writes and
// loads; the rig passes the lanes its data sheet says it passes and fails those just beyond, and
// the five-wheel variant and the ray-cast reference do as docs/physics.md's comparison says, all
// driven by the bench's committed lane driver.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments.h"
#include "rcvsim/scenario/scenario.h"

namespace rcvsim {
namespace {

const std::string kLanes = std::string(RCVSIM_SOURCE_DIR) + "/scenarios/proving_ground";

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Lanes, AreWhatTheGeneratorWritesAndEveryOneLoads) {
  const std::filesystem::path out = std::filesystem::path(testing::TempDir()) / "lanes";
  std::filesystem::remove_all(out);
  const std::string command = std::string(RCVSIM_LANEGEN) + " " + out.string() + " > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  int lanes = 0;
  for (const auto& written : std::filesystem::directory_iterator(out)) {
    const std::filesystem::path committed = kLanes + "/" + written.path().filename().string();
    ASSERT_TRUE(std::filesystem::exists(committed)) << committed << " is not committed";
    EXPECT_EQ(contents(written.path()), contents(committed))
        << committed << " differs from what tools/lanegen writes: regenerate it";
    if (written.path().extension() != ".toml") continue;
    ++lanes;
    Result<Scenario> scenario =
        loadScenario(committed.string(), std::string(RCVSIM_SOURCE_DIR) + "/assets");
    EXPECT_TRUE(scenario.ok()) << scenario.describeErrors();
  }
  EXPECT_GE(lanes, 25);
  for (const auto& committed : std::filesystem::directory_iterator(kLanes))
    EXPECT_TRUE(std::filesystem::exists(out / committed.path().filename()))
        << committed.path() << " is no longer written by tools/lanegen";
}

// All three repetitions: coming back, the rig meets the field's 30 cm posts with its hull's
// nose at their height. With a square nose their top edge held it there at full throttle
// (one repetition of three); the hull's underside rises to its nose and rides up onto them.
TEST(Lanes, TheStepfieldIsCrossedThreeTimes) {
  Result<Scenario> scenario =
      loadScenario(kLanes + "/stepfield.toml", std::string(RCVSIM_SOURCE_DIR) + "/assets");
  ASSERT_TRUE(scenario.ok()) << scenario.describeErrors();
  const LaneRun run = driveLane(scenario->sim, 3, 400);
  EXPECT_EQ(run.repetitions, 3) << (run.stalled ? "stalled" : "") << " after " << run.seconds
                                << " s";
  EXPECT_EQ(run.faults, 0);
}

TEST(Lanes, TheSledIsTiedAndPulledIntoItsZone) {
  Result<Scenario> scenario =
      loadScenario(kLanes + "/sled_tow.toml", std::string(RCVSIM_SOURCE_DIR) + "/assets");
  ASSERT_TRUE(scenario.ok()) << scenario.describeErrors();
  const LaneRun run = driveTowLane(scenario->sim, 120);
  EXPECT_EQ(run.repetitions, 1) << (run.stalled ? "stalled" : "") << " after " << run.seconds
                                << " s";
  EXPECT_EQ(run.result, RunState::Success);
  // the vehicle ended past the zone, 20 m east, with the sled behind it
  ASSERT_FALSE(run.x.empty());
  EXPECT_GT(run.x.back(), 20.0);
}

// the vehicles the lanes compare (rcvsim-bench proving-ground --compare)
enum class Entrant { Rig, FiveWheel, Hinged, Raycast };

struct LaneCase {
  const char* lane;
  bool passes;  ///< one clean repetition; else none before it stalls or slides off
  Entrant entrant = Entrant::Rig;
};

std::string entrantName(Entrant e) {
  switch (e) {
    case Entrant::Rig:
      return "";
    case Entrant::FiveWheel:
      return "_five_wheel";
    case Entrant::Hinged:
      return "_hinged";
    case Entrant::Raycast:
      break;
  }
  return "_raycast";
}

void PrintTo(const LaneCase& c, std::ostream* out) {
  *out << c.lane << entrantName(c.entrant) << (c.passes ? " passes" : " fails");
}

class Lane : public testing::TestWithParam<LaneCase> {};

TEST_P(Lane, PassesWhatTheDataSheetSaysAndFailsJustBeyond) {
  Result<Scenario> scenario = loadScenario(kLanes + "/" + GetParam().lane + ".toml",
                                           std::string(RCVSIM_SOURCE_DIR) + "/assets");
  ASSERT_TRUE(scenario.ok()) << scenario.describeErrors();
  SimulationDef def = scenario->sim;
  if (GetParam().entrant == Entrant::FiveWheel) def.vehicle = fiveWheelVariant(def.vehicle);
  if (GetParam().entrant == Entrant::Hinged) def.vehicle = hingedVariant(def.vehicle);
  const LaneRun run =
      driveLane(def, 1, 300,
                GetParam().entrant == Entrant::Raycast ? LaneRig::Raycast : LaneRig::SphereWheels);
  if (GetParam().passes) {
    EXPECT_EQ(run.repetitions, 1) << (run.stalled ? "stalled" : "") << " after " << run.seconds
                                  << " s";
    EXPECT_EQ(run.faults, 0);
  } else {
    EXPECT_EQ(run.repetitions, 0) << "a repetition in " << run.mean_repetition_s << " s";
    // it stalls, or it slides off the lane's ground and the stability guard ends the run
    EXPECT_TRUE(run.stalled || run.result == RunState::Aborted)
        << "ended " << int(run.result) << " after " << run.seconds << " s";
  }
}

std::string caseName(const testing::TestParamInfo<LaneCase>& info) {
  return std::string(info.param.lane) + entrantName(info.param.entrant);
}

// the data sheet: inclines to 30 degrees (the traction limit is 32.6), hurdles to 0.30 m, gaps
// to 2.0 m; the side slope fails from 20 degrees (it slides sideways off the lane: its friction
// across the tracks holds 16)
INSTANTIATE_TEST_SUITE_P(
    ProvingGround, Lane,
    testing::Values(LaneCase{"incline_30", true}, LaneCase{"incline_35", false},
                    LaneCase{"hurdle_30", true}, LaneCase{"hurdle_40", false},
                    LaneCase{"gap_200", true}, LaneCase{"gap_250", false},
                    LaneCase{"side_slope_10", true}, LaneCase{"side_slope_20", false},
                    LaneCase{"stepfield", true}, LaneCase{"pitch_roll", true},
                    LaneCase{"sustained_speed", true}, LaneCase{"confined_turn", true}),
    caseName);

// docs/physics.md's comparison, every vehicle driven by the same engine and gears: with belts
// the five-road-wheel variant crosses what the rig does (hurdles, the stepfield, the confined
// lane's turn); the hinged-wheel rig (the paper's, its guard a frictionless cuboid) climbs 20
// degrees but stops on a 20 cm hurdle and in the stepfield, its guards on the edges and its
// wheels in the air, where the belt rig's guards are its tracks' lower runs and pull it over;
// the ray-cast reference high-centres on a 10 degree crest, a 20 cm hurdle and over a 0.5 m gap
INSTANTIATE_TEST_SUITE_P(Compared, Lane,
                         testing::Values(LaneCase{"hurdle_30", true, Entrant::FiveWheel},
                                         LaneCase{"stepfield", true, Entrant::FiveWheel},
                                         LaneCase{"confined_turn", true, Entrant::FiveWheel},
                                         LaneCase{"incline_20", true, Entrant::Hinged},
                                         LaneCase{"hurdle_20", false, Entrant::Hinged},
                                         LaneCase{"stepfield", false, Entrant::Hinged},
                                         LaneCase{"gap_50", false, Entrant::Raycast},
                                         LaneCase{"hurdle_20", false, Entrant::Raycast},
                                         LaneCase{"incline_10", false, Entrant::Raycast}),
                         caseName);

}  // namespace
}  // namespace rcvsim
