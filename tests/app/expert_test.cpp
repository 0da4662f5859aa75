// A scenario's expert path: read from its recording, and replayed only from a recording
// without one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "expert.h"
#include "rcvsim/core/files.h"
#include "rcvsim/sim/recording.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

const std::string kSource = RCVSIM_SOURCE_DIR;

// the training yard's file copied into a scratch folder, loaded, with an expert of `path`
// (two seconds standing still) written beside it as experts/training_yard.rec
Scenario yardWithExpert(const std::string& folder, std::vector<Eigen::Vector2d> path) {
  const fs::path dir = fs::path(testing::TempDir()) / folder;
  fs::remove_all(dir);
  fs::create_directories(dir / "experts");
  std::ifstream in(kSource + "/scenarios/training_yard.toml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(writeFileAtomically((dir / "training_yard.toml").string(), text.str()).ok());
  Result<Scenario> scenario =
      loadScenario((dir / "training_yard.toml").string(), kSource + "/assets");
  EXPECT_TRUE(scenario.ok()) << scenario.describeErrors();
  Recording expert;
  expert.scenario_name = "training_yard.toml";
  expert.scenario_text = scenario->source_text;
  for (int i = 0; i < 480; ++i) expert.append(ControlFrame{});
  expert.path = std::move(path);
  EXPECT_TRUE(writeRecording((dir / "experts/training_yard.rec").string(), expert).ok());
  return std::move(scenario).value();
}

TEST(Expert, ThePathIsReadFromTheRecordingNotReplayed) {
  // a path the recording's controls (standing still at the spawn) could never drive
  const std::vector<Eigen::Vector2d> planted = {{10, 20}, {11, 20.5}, {12, 21}};
  const std::optional<ExpertPath> read = expertPath(yardWithExpert("expert_kept", planted));
  ASSERT_TRUE(read);
  EXPECT_DOUBLE_EQ(read->time_s, 2.0);
  ASSERT_EQ(read->points.size(), planted.size());
  for (size_t i = 0; i < planted.size(); ++i)
    EXPECT_LT((read->points[i] - planted[i]).norm(), 1e-4);
}

TEST(Expert, ARecordingWithoutAPathIsReplayed) {
  const std::optional<ExpertPath> replayed = expertPath(yardWithExpert("expert_replayed", {}));
  ASSERT_TRUE(replayed);
  // sampled every 0.1 s over 2 s, standing at the spawn (the yard's origin)
  EXPECT_GE(replayed->points.size(), 20u);
  for (const Eigen::Vector2d& p : replayed->points) EXPECT_LT(p.norm(), 0.5);
}

}  // namespace
}  // namespace rcvsim
