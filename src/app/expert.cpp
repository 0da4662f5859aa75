#include "expert.h"

#include <filesystem>
#include <map>

#include "rcvsim/core/log.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

namespace {

// the expert's recording when it is one of this scenario as the file reads now
std::optional<Recording> expertRecording(const Scenario& scenario) {
  const std::string path = expertRecordingPath(scenario);
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return std::nullopt;
  Result<Recording> recording = readRecording(path);
  if (!recording) {
    logWarning("the expert recording is unreadable: " + recording.describeErrors());
    return std::nullopt;
  }
  if (recording->scenario_text != scenario.source_text) {
    logWarning(path + " was recorded on another version of " + scenario.source_path +
               "; record it again (tools/record-solutions)");
    return std::nullopt;
  }
  return std::move(recording).value();
}

std::optional<ExpertPath> replayExpertOnce(const Scenario& scenario);

}  // namespace

std::string scenarioFileName(const Scenario& scenario) {
  const std::string& source = scenario.source_path;
  const size_t hash = source.rfind('#');
  return std::filesystem::path(hash == std::string::npos ? source : source.substr(hash + 1))
      .filename()
      .string();
}

std::string expertRecordingPath(const Scenario& scenario) {
  const std::filesystem::path file(scenarioFileName(scenario));
  return (std::filesystem::path(scenario.base_dir) / "experts" / file.stem()).string() + ".rec";
}

double expertTime(const Scenario& scenario) {
  const std::optional<Recording> recording = expertRecording(scenario);
  return recording ? double(recording->frame_count) / recording->step_hz : 0.0;
}

std::optional<ExpertPath> replayExpert(const Scenario& scenario) {
  // `rcvsim score` assesses many runs of one scenario in a process: replay its expert once
  static std::map<std::string, std::optional<ExpertPath>> replayed;
  const std::string key = expertRecordingPath(scenario) + '\n' + scenario.source_text;
  if (const auto known = replayed.find(key); known != replayed.end()) return known->second;
  return replayed[key] = replayExpertOnce(scenario);
}

namespace {

std::optional<ExpertPath> replayExpertOnce(const Scenario& scenario) {
  const std::optional<Recording> recording = expertRecording(scenario);
  if (!recording) return std::nullopt;
  SimulationDef def = scenario.sim;
  def.seed = recording->seed;
  def.step_hz = recording->step_hz;
  Result<std::unique_ptr<Simulation>> made = Simulation::create(def);
  if (!made) return std::nullopt;
  Simulation& sim = *made.value();
  ReplayAutopilot driver(*recording);
  ExpertPath path;
  path.file = expertRecordingPath(scenario);
  path.time_s = double(recording->frame_count) / recording->step_hz;
  const double every = RunSeries{}.dt_s;
  double next = 0.0;
  for (uint64_t i = 0; i < recording->frame_count; ++i) {
    sim.step(driver.next(sim.time()));
    if (sim.time() + 1e-9 < next) continue;
    next += every;
    path.points.push_back(sim.vehicle().chassisPose().position.head<2>());
  }
  if (sim.stateHash() != recording->final_hash)
    logWarning(path.file +
               " no longer replays to its recorded end (the physics changed); "
               "record it again (tools/record-solutions)");
  return path;
}

}  // namespace

}  // namespace rcvsim
