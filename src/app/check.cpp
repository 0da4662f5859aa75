#include "check.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "options.h"
#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/core/toml_reader.h"
#include "rcvsim/input/bindings.h"
#include "rcvsim/render/model.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/build_cost.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/world/terrain.h"
#include "run_inputs.h"
#include "session.h"

namespace rcvsim {

namespace {

void printErrors(const std::vector<Error>& errors) {
  for (const Error& e : errors) std::fprintf(stderr, "rcvsim: %s\n", e.describe().c_str());
}

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

// the kind of a file that could not be read, from its name alone: its loader says why
FileKind kindByName(const std::string& path) {
  const std::string extension = lowerExtension(path);
  if (extension == ".rec") return FileKind::Recording;
  if (extension == ".png") return FileKind::Heightmap;
  if (extension == ".gltf" || extension == ".glb") return FileKind::Model;
  return FileKind::Scenario;
}

Result<std::string> checkScenario(const std::string& path, const AppPaths& app) {
  AppOptions options;
  options.scenario_path = path;
  std::string vehicle_text;
  Result<Scenario> scenario = loadRunScenario(options, app, vehicle_text);
  if (!scenario) return scenario.errors();
  const BuildCost cost = estimateBuildCost(scenario.value());
  char text[160];
  std::snprintf(text, sizeof text, "; builds in about %.1f s, %.0f MB, %.0f plants", cost.seconds,
                cost.memory_mb, cost.totalPlants());
  return "scenario: " + shortened(scenario->name) + text;
}

Result<std::string> checkCourse(const std::string& path, const AppPaths& app) {
  Result<Course> course = loadRunCourse(path, app);
  if (!course) return course.errors();
  return "course: " + shortened(course->name) + ", " + std::to_string(course->exercises().size()) +
         " exercises in " + std::to_string(course->modules.size()) + " modules";
}

Result<std::string> checkRecording(const std::string& path, const AppPaths& app) {
  Result<Recording> recording = readRecording(path);
  if (!recording) return recording.errors();
  Result<Scenario> scenario = replayScenario(recording.value(), path, app);
  if (!scenario) return scenario.errors();
  return "recording of " + quote(scenario->name) + ", " + std::to_string(recording->frame_count) +
         " steps";
}

Result<std::string> checkModel(const std::string& path) {
  Result<ModelData> model = loadModel(path);
  if (!model) return model.errors();
  return "model: " + std::to_string(model->parts.size()) + " parts, " +
         std::to_string(model->triangleCount()) + " triangles";
}

Result<std::string> checkHeightmap(const std::string& path) {
  // read as a scenario's [terrain] heightmap is, at the default spacing and heights
  const TerrainDef terrain;
  Result<Heightfield> field = loadHeightmapImage(path, terrain.heightmap_spacing,
                                                 terrain.heightmap_min, terrain.heightmap_max);
  if (!field) return field.errors();
  char text[96];
  std::snprintf(text, sizeof text, "heightmap: %d x %d samples, %.0f x %.0f m at %.2f m",
                field->columns, field->rows, field->width(), field->depth(),
                terrain.heightmap_spacing);
  return std::string(text);
}

// what checking the file as `kind` found: each kind is loaded by the function a run loads it with
Result<std::string> checkAs(FileKind kind, const std::string& path, const AppPaths& app) {
  switch (kind) {
    case FileKind::Recording:
      return checkRecording(path, app);
    case FileKind::Model:
      return checkModel(path);
    case FileKind::Heightmap:
      return checkHeightmap(path);
    case FileKind::Vehicle: {
      Result<TrackedVehicleSettings> vehicle = loadVehicleSettings(path);
      if (!vehicle) return vehicle.errors();
      return "vehicle file: " + shortened(vehicle->name);
    }
    case FileKind::Bindings: {
      Result<InputConfig> bindings = loadInputConfig(path);
      if (!bindings) return bindings.errors();
      return std::string("input bindings");
    }
    case FileKind::Script: {
      Result<ScriptedAutopilot> script = ScriptedAutopilot::load(path);
      if (!script) return script.errors();
      return std::string("autopilot script");
    }
    case FileKind::Course:
      return checkCourse(path, app);
    case FileKind::Scenario:
      break;
  }
  return checkScenario(path, app);
}

}  // namespace

FileKind fileKindOf(const std::string& path, const std::string& text) {
  const std::string extension = lowerExtension(path);
  if (text.starts_with("rcvsim-recording") || extension == ".rec") return FileKind::Recording;
  if (text.starts_with("\x89PNG") || extension == ".png") return FileKind::Heightmap;
  if (text.starts_with("glTF") || extension == ".gltf" || extension == ".glb")
    return FileKind::Model;
  // TOML: the top-level keys tell the rest
  if (text.size() > kMaxTomlKindBytes) return FileKind::Scenario;
  Result<toml::table> doc = parseToml(text, "");
  if (!doc) return FileKind::Scenario;          // its syntax error is reported as a scenario's
  if (doc->empty()) return FileKind::Bindings;  // nothing set: every binding its default
  bool bindings = true, vehicle = false;
  for (const auto& [key, node] : doc.value()) {
    const std::string_view name = key.str();
    if (name == "command") return FileKind::Script;
    if (name == "modules") return FileKind::Course;
    bindings &= name == "ramp" || name == "keyboard" || name == "gamepad";
    vehicle |= name == "body" || name == "tracks" || name == "guard" || name == "drive" ||
               name == "contact";
  }
  if (bindings) return FileKind::Bindings;
  return vehicle ? FileKind::Vehicle : FileKind::Scenario;
}

Result<std::string> checkFile(const std::string& path, const AppPaths& app) {
  // read whole only to tell the kind, within the largest any loader takes; a file that cannot be
  // read is left to the loader its name suggests, which says why as a run would
  Result<std::string> text = readFileLimited(path, RecordingLimits{}.max_file_bytes, "file");
  return checkAs(text ? fileKindOf(path, text.value()) : kindByName(path), path, app);
}

int checkFiles(const std::vector<std::string>& paths, const AppPaths& app) {
  int failed = 0;
  for (const std::string& path : paths) {
    Result<std::string> verdict = checkFile(path, app);
    if (verdict) {
      std::printf("ok      %s (%s)\n", path.c_str(), verdict->c_str());
    } else {
      ++failed;
      std::printf("invalid %s\n", path.c_str());
      std::fflush(stdout);
      printErrors(verdict.errors());
    }
  }
  std::printf("%zu checked, %d invalid\n", paths.size(), failed);
  return failed ? kExitBadInput : kExitSuccess;
}

}  // namespace rcvsim
