// rcvsim: the simulator's entry point. For now every run is headless: it drives the default
// world with an autopilot or a recording and prints a summary with the state hash.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>

#include "options.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

namespace {

std::string defaultVehiclePath() {
  if (const char* assets = std::getenv("RCVSIM_ASSETS"))
    return std::string(assets) + "/vehicles/mv3.toml";
  return std::string(RCVSIM_ASSETS_DIR) + "/vehicles/mv3.toml";
}

int printErrors(const std::vector<Error>& errors) {
  for (const Error& e : errors) std::fprintf(stderr, "rcvsim: %s\n", e.describe().c_str());
  return 2;
}

// replays recorded frames, then holds the last one (never reached: the run stops at the end)
class RecordedDriver : public Autopilot {
 public:
  explicit RecordedDriver(const std::vector<ControlFrame>& frames) : frames_(frames) {}
  ControlFrame next(double) override {
    return index_ < frames_.size() ? frames_[index_++] : ControlFrame{};
  }

 private:
  const std::vector<ControlFrame>& frames_;
  size_t index_ = 0;
};

class IdleDriver : public Autopilot {
 public:
  ControlFrame next(double) override { return {}; }
};

Status writeJson(const std::string& path, const Simulation& sim, const Pose& pose, int events) {
  std::ofstream out(path);
  out.precision(17);
  out << "{\n  \"distance_m\": " << sim.distanceTravelled() << ",\n  \"state_hash\": \""
      << hashToHex(sim.stateHash()) << "\",\n  \"seconds\": " << sim.time()
      << ",\n  \"steps\": " << sim.stepCount()
      << ",\n  \"final_pose\": {\"x\": " << pose.position.x() << ", \"y\": " << pose.position.y()
      << ", \"z\": " << pose.position.z() << ", \"yaw_deg\": " << pose.yaw() * 180 / M_PI
      << "},\n  \"stability_resets\": " << sim.stabilityResets() << ",\n  \"events\": " << events
      << "\n}\n";
  if (!out) return Error{path, 0, 0, "", "cannot write JSON summary"};
  return Ok{};
}

int run(const AppOptions& options) {
  Recording recording;
  if (options.replay_path) {
    Result<Recording> loaded = readRecording(*options.replay_path);
    if (!loaded) return printErrors(loaded.errors());
    recording = std::move(loaded).value();
    if (recording.world != "default")
      return printErrors(
          {Error{*options.replay_path, 0, 0, "world", "unknown world '" + recording.world + "'"}});
  } else {
    recording.seed = options.seed;
    recording.step_hz = options.step_hz;
    recording.vehicle = options.vehicle_path;
  }

  SimulationDef def;
  def.world = defaultWorld();
  def.seed = recording.seed;
  def.step_hz = recording.step_hz;
  const std::string vehicle_path =
      recording.vehicle.empty() ? defaultVehiclePath() : recording.vehicle;
  Result<TrackedVehicleSettings> vehicle = loadVehicleSettings(vehicle_path);
  if (!vehicle) return printErrors(vehicle.errors());
  def.vehicle = vehicle.value();

  std::unique_ptr<Autopilot> driver;
  if (options.replay_path) {
    driver = std::make_unique<RecordedDriver>(recording.frames);
  } else if (options.autopilot == "flipflop") {
    driver = std::make_unique<FlipFlopAutopilot>();
  } else if (options.autopilot == "none") {
    driver = std::make_unique<IdleDriver>();
  } else {
    Result<ScriptedAutopilot> script = ScriptedAutopilot::load(options.autopilot.substr(7));
    if (!script) return printErrors(script.errors());
    driver = std::make_unique<ScriptedAutopilot>(std::move(script).value());
  }

  Result<std::unique_ptr<Simulation>> created = Simulation::create(def);
  if (!created) return printErrors(created.errors());
  Simulation& sim = *created.value();
  const uint64_t steps = options.replay_path
                             ? recording.frames.size()
                             : static_cast<uint64_t>(std::llround(options.seconds * def.step_hz));
  std::vector<ControlFrame> recorded;
  int event_count = 0;
  const auto wall_start = std::chrono::steady_clock::now();
  while (sim.stepCount() < steps) {
    const ControlFrame control = driver->next(sim.time());
    if (options.record_path) recorded.push_back(control);
    sim.step(control);
    for (const Event& e : sim.takeEvents()) {
      ++event_count;
      if (!options.quiet)
        std::printf("[t=%7.3f] %s: %s\n", e.time, eventKindName(e.kind), e.detail.c_str());
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const Pose pose = sim.vehicle().chassisPose();
  const uint64_t hash = sim.stateHash();
  std::printf("rcvsim: %.2f s simulated in %llu steps of 1/%g s (%.2f s wall, %.0fx real time)\n",
              sim.time(), static_cast<unsigned long long>(sim.stepCount()), def.step_hz, wall,
              wall > 0 ? sim.time() / wall : 0.0);
  std::printf("distance_m   %.3f\n", sim.distanceTravelled());
  std::printf("final_pose   x %.3f  y %.3f  z %.3f  yaw %.1f deg\n", pose.position.x(),
              pose.position.y(), pose.position.z(), pose.yaw() * 180 / M_PI);
  std::printf("resets       %d\n", sim.stabilityResets());
  std::printf("state_hash   %s\n", hashToHex(hash).c_str());

  if (options.json_path)
    if (Status s = writeJson(*options.json_path, sim, pose, event_count); !s)
      return printErrors(s.errors());
  if (options.record_path) {
    recording.frames = std::move(recorded);
    recording.final_hash = hash;
    if (Status s = writeRecording(*options.record_path, recording); !s)
      return printErrors(s.errors());
    std::printf("recorded     %zu frames to %s\n", recording.frames.size(),
                options.record_path->c_str());
  }
  if (options.replay_path) {
    if (hash != recording.final_hash) {
      std::fprintf(stderr, "rcvsim: replay diverged: state hash %s, recording says %s\n",
                   hashToHex(hash).c_str(), hashToHex(recording.final_hash).c_str());
      return 1;
    }
    std::printf("replay       matches the recorded state hash\n");
  }
  return 0;
}

}  // namespace
}  // namespace rcvsim

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  rcvsim::Result<rcvsim::AppOptions> options = rcvsim::parseAppOptions(args);
  if (!options) {
    rcvsim::printErrors(options.errors());
    std::fputs(rcvsim::appUsage(), stderr);
    return 2;
  }
  if (options->help) {
    std::fputs(rcvsim::appUsage(), stdout);
    return 0;
  }
  return rcvsim::run(options.value());
}
