// Every shipped scenario survives the editor: loaded, every entity written again where it is
// (moved onto its own place, turned to its own heading), saved and loaded back, it is the same
// world with the same objectives and criteria, and its solution ends in the same state hash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rcvsim/core/files.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/editor/editor_model.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/simulation.h"
#include "solution_hashes.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

const std::string kSource = RCVSIM_SOURCE_DIR;
const std::string kAssets = kSource + "/assets";

// the entities as the editor sees them, one a line: what must read back the same
std::string describe(const EditorModel& model) {
  std::ostringstream out;
  for (const EntityShape& e : model.entities())
    out << e.table << " " << e.label << " " << e.centre.transpose() << " " << e.yaw_deg << " "
        << e.extent.transpose() << " " << e.height << "\n";
  const Scenario& s = model.scenario();
  for (const Objective& o : s.sim.objectives) out << describeObjective(o) << "\n";
  out << s.criteria.size() << " criteria, " << s.sim.surfaces.size() << " surfaces\n";
  return out.str();
}

// every entity written again where it stands, as a drag and a turn onto its own place do
EditorModel rewritten(const std::string& source, const std::string& copy) {
  Result<std::string> text = scenarioFromTemplate(ScenarioTemplate::Copy, source, copy);
  EXPECT_TRUE(text) << text.describeErrors();
  Result<EditorModel> made = EditorModel::create(copy, text.value(), kAssets);
  EXPECT_TRUE(made) << made.describeErrors();
  EditorModel model = std::move(made).value();
  for (const EntityShape& e : model.entities()) {
    EXPECT_TRUE(model.move(e.id, e.centre)) << e.table;
    if (e.turns) {
      EXPECT_TRUE(model.turn(e.id, e.yaw_deg)) << e.table;
    }
    if (e.resizes) {
      EXPECT_TRUE(model.resize(e.id, e.extent)) << e.table;
    }
  }
  EXPECT_TRUE(model.save());
  return model;
}

uint64_t solutionHash(const Scenario& scenario, const std::string& script_path) {
  Result<ScriptedAutopilot> script = ScriptedAutopilot::load(script_path);
  EXPECT_TRUE(script) << script.describeErrors();
  Result<std::unique_ptr<Simulation>> made = Simulation::create(scenario.sim);
  EXPECT_TRUE(made) << made.describeErrors();
  Simulation& sim = *made.value();
  const double end = scenario.sim.time_limit_s + 1.0;
  while (sim.runState() == RunState::Running && sim.time() < end)
    sim.step(script->next(sim.time()));
  EXPECT_EQ(sim.runState(), RunState::Success);
  return sim.stateHash();
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(RoundTrip, LoadSaveLoadKeepsTheWorldAndTheSolutionsHash) {
  const std::string file = GetParam();
  const std::string source = kSource + "/scenarios/" + file;
  Result<TemporaryFolder> dir = TemporaryFolder::create("rcvsim-round-trip-");
  ASSERT_TRUE(dir);
  const std::string copy = dir->path() + "/" + fs::path(file).filename().string();
  Result<EditorModel> original = EditorModel::open(source, kAssets);
  ASSERT_TRUE(original) << original.describeErrors();
  const EditorModel edited = rewritten(source, copy);
  Result<EditorModel> reloaded = EditorModel::open(copy, kAssets);
  ASSERT_TRUE(reloaded) << reloaded.describeErrors();
  EXPECT_EQ(describe(reloaded.value()), describe(original.value()));
  // the same world to the bit: the state hash after two seconds standing still
  const Scenario& a = original->scenario();
  const Scenario& b = reloaded->scenario();
  Result<std::unique_ptr<Simulation>> sa = Simulation::create(a.sim);
  Result<std::unique_ptr<Simulation>> sb = Simulation::create(b.sim);
  ASSERT_TRUE(sa && sb);
  for (int i = 0; i < 2 * int(a.sim.step_hz); ++i) {
    sa.value()->step({});
    sb.value()->step({});
  }
  EXPECT_EQ(sa.value()->stateHash(), sb.value()->stateHash());
  const std::string name = fs::path(file).stem().string();
  const std::string solution = kSource + "/tests/scenario/solutions/" + name + ".toml";
  if (file.find('/') == std::string::npos && fs::exists(solution)) {
    EXPECT_EQ(hashToHex(solutionHash(b, solution)), test::expectedSolutionHash(kSource, name));
  }
}

std::vector<std::string> shippedScenarios() {
  std::vector<std::string> files;
  for (const char* folder : {"", "proving_ground/"})
    for (const auto& entry : fs::directory_iterator(kSource + "/scenarios/" + folder))
      if (entry.path().extension() == ".toml")
        files.push_back(folder + entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  if (info.param.find('/') != std::string::npos) name = "lane_" + name;
  return name;
}

INSTANTIATE_TEST_SUITE_P(Shipped, RoundTrip, ::testing::ValuesIn(shippedScenarios()), testName);

}  // namespace
}  // namespace rcvsim
