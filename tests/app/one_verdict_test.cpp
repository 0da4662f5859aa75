// One verdict: what `--check` refuses a run refuses, with the same message and exit status 2, and
// the other way round; `--check` tells a file's kind from its content and name before it reads it
// as that kind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "../support/app_process.h"
#include "app_paths.h"
#include "check.h"
#include "rcvsim/core/files.h"
#include "rcvsim/core/toml_reader.h"
#include "rcvsim/input/bindings.h"
#include "rcvsim/render/model.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/world/terrain.h"
#include "run_inputs.h"
#include "session.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;
using test::AppRun;
using test::rcvsim;

const std::string kSource = RCVSIM_SOURCE_DIR;

// the lines of the output that are errors ("rcvsim: file:line: ..."), without the prefix
std::vector<std::string> errorLines(const std::string& output) {
  std::vector<std::string> lines;
  for (size_t at = 0; (at = output.find("rcvsim: ", at)) != std::string::npos;) {
    const size_t end = output.find('\n', at);
    lines.push_back(output.substr(at + 8, end - at - 8));
    at = end;
  }
  return lines;
}

// `--check` and a run of the scenario both refuse it, exit status 2, with the same error lines
void expectOneRefusal(const fs::path& dir, const std::string& scenario, const std::string& says) {
  const AppRun check = rcvsim({"--check", scenario}, dir);
  const AppRun run =
      rcvsim({"--no-render", "--seconds", "1", "--autopilot", "none", "--scenario", scenario}, dir);
  EXPECT_EQ(check.exit, 2) << check.output;
  EXPECT_EQ(run.exit, 2) << run.output;
  EXPECT_EQ(errorLines(check.output), errorLines(run.output)) << check.output << run.output;
  EXPECT_NE(run.output.find(says), std::string::npos) << run.output;
}

TEST(OneVerdict, ABadModelIsRefusedByARunAsByCheck) {
  // a run warned and drew a box (exit 5) where --check refused the model (exit 2)
  const fs::path dir = test::scratchFolder("verdict_model");
  std::ofstream(dir / "broken.gltf") << R"({"asset":{"version":"2.0"},"scene":tru})";
  std::ofstream(dir / "boxed.toml") << "name = \"boxed\"\n[[props]]\nname = \"thing\"\n"
                                       "kind = \"crate\"\nmesh = \"broken.gltf\"\nx = 6\ny = 0\n";
  expectOneRefusal(dir, "boxed.toml", "broken.gltf:1:39: prop \"thing\": not valid JSON");
}

TEST(OneVerdict, AVehicleOfFortyCamerasIsRefusedByCheckAsByARun) {
  // --check passed it; the run refused a fault on a camera past the 32nd
  const fs::path dir = test::scratchFolder("verdict_cameras");
  std::string cameras;
  for (int i = 0; i < 40; ++i)
    cameras += "[[cameras]]\nname = \"cam" + std::to_string(i) + "\"\nposition = [1.0, 0.0, 1.0]\n";
  std::ofstream(dir / "forty.toml") << cameras;
  std::ofstream(dir / "s.toml") << "name = \"forty\"\n[vehicle]\nfile = \"forty.toml\"\n[link]\n"
                                   "kind = \"digital\"\n[[faults]]\nat_s = 0.1\n"
                                   "kind = \"camera_fail\"\ncamera = \"cam35\"\n";
  expectOneRefusal(dir, "s.toml", "cameras: 40 cameras, more than the 32 a vehicle may have");
}

TEST(OneVerdict, CheckTellsAFilesKindByItsContentAndName) {
  const fs::path dir = test::scratchFolder("verdict_kinds");
  std::ofstream(dir / "empty.toml") << "";
  const AppRun run = rcvsim({"--check", kSource + "/assets/models/barrel.gltf",
                             kSource + "/scenarios/proving_ground/pitch_roll.png", "empty.toml"},
                            dir);
  EXPECT_EQ(run.exit, 0) << run.output;
  // a .gltf and a .png were read as TOML, an empty bindings file checked as a scenario
  EXPECT_NE(run.output.find("barrel.gltf (model: 3 parts"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("pitch_roll.png (heightmap: 81 x 21 samples"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("empty.toml (input bindings)"), std::string::npos) << run.output;
  // by the first bytes whatever the name
  EXPECT_EQ(fileKindOf("x.toml", "\x89PNG\r\n"), FileKind::Heightmap);
  EXPECT_EQ(fileKindOf("x.toml", "glTF\x02"), FileKind::Model);
  EXPECT_EQ(fileKindOf("x.txt", "rcvsim-recording 2\n"), FileKind::Recording);
  EXPECT_EQ(fileKindOf("x.toml", "[[command]]\nat = 1\n"), FileKind::Script);
  EXPECT_EQ(fileKindOf("x.toml", "[body]\nmass_kg = 1\n"), FileKind::Vehicle);
  EXPECT_EQ(fileKindOf("x.toml", "name = \"s\"\n"), FileKind::Scenario);
  EXPECT_EQ(fileKindOf("x.toml", "name = \"c\"\n[[modules]]\nname = \"m\"\n"), FileKind::Course);
}

// What a run makes of `path` as a file of `kind`: the loading Session::create, the driver, the
// bindings and the renderer do, up to the build.
Status runVerdict(FileKind kind, const std::string& path, const AppPaths& paths) {
  AppOptions options;
  std::string vehicle_text;
  switch (kind) {
    case FileKind::Scenario:
      options.scenario_path = path;
      break;
    case FileKind::Vehicle:
      options.vehicle_path = path;  // over the default scenario's, as --vehicle
      break;
    case FileKind::Bindings:
      if (Result<InputConfig> b = loadInputConfig(path); !b) return b.errors();
      return Ok{};
    case FileKind::Script:
      if (Result<ScriptedAutopilot> s = ScriptedAutopilot::load(path); !s) return s.errors();
      return Ok{};
    case FileKind::Model:
      if (Result<ModelData> m = loadModel(path); !m) return m.errors();
      return Ok{};
    case FileKind::Heightmap: {
      const TerrainDef t;
      Result<Heightfield> h =
          loadHeightmapImage(path, t.heightmap_spacing, t.heightmap_min, t.heightmap_max);
      if (!h) return h.errors();
      return Ok{};
    }
    case FileKind::Course:
      if (Result<Course> c = loadRunCourse(path, paths); !c) return c.errors();
      return Ok{};
    case FileKind::Recording: {
      Result<Recording> r = readRecording(path);
      if (!r) return r.errors();
      if (Result<Scenario> s = replayScenario(r.value(), path, paths); !s) return s.errors();
      return Ok{};
    }
  }
  if (Result<Scenario> s = loadRunScenario(options, paths, vehicle_text); !s) return s.errors();
  return Ok{};
}

// The files of a folder and what a run takes them for: none for the simulation target's seeds,
// a scenario and a script in one, which are checked as what --check tells them to be.
struct Role {
  std::string glob_folder, extension;
  std::optional<FileKind> kind;
};

TEST(OneVerdict, EveryShippedAndFuzzCorpusFileGetsTheSameVerdictFromCheckAndARun) {
  const AppPaths paths = findAppPaths();
  std::vector<Role> roles = {{"scenarios", ".toml", FileKind::Scenario},
                             {"scenarios/proving_ground", ".toml", FileKind::Scenario},
                             {"tests/scenarios/bad", ".toml", FileKind::Scenario},
                             {"assets/vehicles", ".toml", FileKind::Vehicle},
                             {"assets/input", ".toml", FileKind::Bindings},
                             {"tests/scenario/solutions", ".toml", FileKind::Script},
                             {"scenarios/experts", ".rec", FileKind::Recording},
                             {"courses", ".toml", FileKind::Course},
                             {"tests/records/bad", ".toml", FileKind::Course}};
  for (const auto& [folder, kind] :
       {std::pair{"scenario", FileKind::Scenario}, std::pair{"vehicle", FileKind::Vehicle},
        std::pair{"autopilot", FileKind::Script}, std::pair{"bindings", FileKind::Bindings},
        std::pair{"recording", FileKind::Recording}, std::pair{"model", FileKind::Model},
        std::pair{"heightmap", FileKind::Heightmap}, std::pair{"score", FileKind::Recording}})
    roles.push_back({std::string("tests/fuzz/corpus/") + folder, "", kind});
  roles.push_back({"tests/fuzz/corpus/simulation", "", std::nullopt});
  size_t files = 0, refused = 0;
  for (const Role& role : roles) {
    for (const fs::directory_entry& e : fs::directory_iterator(kSource + "/" + role.glob_folder)) {
      if (!e.is_regular_file()) continue;
      if (!role.extension.empty() && e.path().extension() != role.extension) continue;
      const std::string path = e.path().string();
      SCOPED_TRACE(path);
      ++files;
      Result<std::string> text = readFileLimited(path, RecordingLimits{}.max_file_bytes);
      ASSERT_TRUE(text.ok());
      const FileKind told = fileKindOf(path, text.value());
      // TOML that does not parse is told a scenario: its syntax error is every loader's
      if (role.kind && told != *role.kind) {
        EXPECT_FALSE(parseToml(text.value(), path).ok()) << "told as another kind";
      }
      const Result<std::string> check = checkFile(path, paths);
      const Status run = runVerdict(role.kind.value_or(told), path, paths);
      EXPECT_EQ(check.ok(), run.ok()) << check.describeErrors() << run.describeErrors();
      EXPECT_EQ(check.describeErrors(), run.describeErrors());
      refused += !run.ok();
    }
  }
  // every kind of file is there, and the bad examples are refused
  EXPECT_GT(files, 90u);
  EXPECT_GE(refused, 13u);
}

}  // namespace
}  // namespace rcvsim
