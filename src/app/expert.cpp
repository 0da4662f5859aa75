#include "expert.h"

#include <filesystem>
#include <map>
#include <vector>

#include "app_paths.h"
#include "rcvsim/core/log.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

namespace {

// a scenario a recording carried, read as "run.rec#breach.toml"
bool carriedByARecording(const Scenario& scenario) {
  return scenario.source_path.find('#') != std::string::npos;
}

// experts/<file stem>.rec in `folder`
std::string expertIn(const std::filesystem::path& folder, const Scenario& scenario) {
  return (folder / "experts" / std::filesystem::path(scenarioFileName(scenario)).stem()).string() +
         ".rec";
}

// Where the expert of the scenario may lie: beside it; for a scenario a recording carried, whose
// folder is the recording's own, also among the shipped scenarios' experts.
std::vector<std::string> expertCandidates(const Scenario& scenario) {
  std::vector<std::string> candidates = {expertIn(scenario.base_dir, scenario)};
  if (carriedByARecording(scenario))
    candidates.push_back(expertIn(findAppPaths().scenarios, scenario));
  return candidates;
}

struct Expert {
  std::string path;
  Recording recording;
};

// the expert's recording where it is one of this scenario as the file reads now
std::optional<Expert> expertRecording(const Scenario& scenario) {
  for (const std::string& path : expertCandidates(scenario)) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) continue;
    Result<Recording> recording = readRecording(path);
    if (!recording) {
      logWarning("the expert recording is unreadable: " + recording.describeErrors());
      return std::nullopt;
    }
    if (recording->scenario_text == scenario.source_text)
      return Expert{path, std::move(recording).value()};
    // a replayed scenario named as a shipped one need not be it: that is no cause for a warning
    if (carriedByARecording(scenario)) continue;
    logWarning(path + " was recorded on another version of " + scenario.source_path +
               "; record it again (tools/record-solutions)");
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<ExpertPath> expertPathOnce(const Scenario& scenario, const Expert& expert);

}  // namespace

std::string scenarioFileName(const Scenario& scenario) {
  const std::string& source = scenario.source_path;
  const size_t hash = source.rfind('#');
  return std::filesystem::path(hash == std::string::npos ? source : source.substr(hash + 1))
      .filename()
      .string();
}

double expertTime(const Scenario& scenario) {
  const std::optional<Expert> expert = expertRecording(scenario);
  return expert ? double(expert->recording.frame_count) / expert->recording.step_hz : 0.0;
}

std::optional<ExpertPath> expertPath(const Scenario& scenario) {
  // `rcvsim score` assesses many runs of one scenario in a process: find its expert's path once
  static std::map<std::string, std::optional<ExpertPath>> paths;
  const std::optional<Expert> expert = expertRecording(scenario);
  if (!expert) return std::nullopt;
  const std::string key = expert->path + '\n' + scenario.source_text;
  if (const auto known = paths.find(key); known != paths.end()) return known->second;
  return paths[key] = expertPathOnce(scenario, *expert);
}

namespace {

std::optional<ExpertPath> expertPathOnce(const Scenario& scenario, const Expert& expert) {
  const Recording& recording = expert.recording;
  // A recording keeps its path: replaying the expert took as long as the run being scored, and
  // the end screen waited for it (rubble_field: 2.4 s on this machine).
  if (!recording.path.empty())
    return ExpertPath{expert.path, double(recording.frame_count) / recording.step_hz,
                      recording.path};
  SimulationDef def = scenario.sim;
  def.seed = recording.seed;
  def.step_hz = recording.step_hz;
  Result<std::unique_ptr<Simulation>> made = Simulation::create(def);
  if (!made) return std::nullopt;
  Simulation& sim = *made.value();
  ReplayAutopilot driver(recording);
  ExpertPath path;
  path.file = expert.path;
  path.time_s = double(recording.frame_count) / recording.step_hz;
  const double every = RunSeries{}.dt_s;
  double next = 0.0;
  for (uint64_t i = 0; i < recording.frame_count; ++i) {
    sim.step(driver.next(sim.time()));
    if (sim.time() + 1e-9 < next) continue;
    next += every;
    path.points.push_back(sim.vehicle().chassisPose().position.head<2>());
  }
  if (sim.stateHash() != recording.final_hash)
    logWarning(path.file +
               " no longer replays to its recorded end (the physics changed); "
               "record it again (tools/record-solutions)");
  return path;
}

}  // namespace

}  // namespace rcvsim
