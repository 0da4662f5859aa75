// One run of the simulator: the simulation, its driver (the operator or an autopilot), the
// views, the sound and the input, wired together and stepped until the run ends.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app_paths.h"
#include "options.h"
#include "rcvsim/audio/audio_engine.h"
#include "rcvsim/audio/wav.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/input/control_input.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {

/// Wall-clock figures of a run.
struct RunTimings {
  double wall_s = 0.0;           ///< seconds the run took
  double first_frame_s = 0.0;    ///< from process start to the first frame drawn
  std::vector<double> frame_ms;  ///< every frame's render time, in order
};

class Session {
 public:
  /// Loads the scenario (or the recording's), builds the simulation and whatever the options
  /// ask for: a window or a headless context, input, sound.
  static Result<std::unique_ptr<Session>> create(const AppOptions& options, const AppPaths& paths);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Steps and draws until the run ends: its objectives settled, the operator quits, or the
  /// step budget is spent.
  void run();

  /// The simulation, as it stands.
  const Simulation& simulation() const { return *sim_; }
  /// The scenario it runs.
  const Scenario& scenario() const { return scenario_; }
  /// The path the scenario was loaded from.
  const std::string& scenarioPath() const { return scenario_path_; }
  /// The recording being replayed, if any.
  const std::optional<Recording>& replay() const { return replay_; }
  /// What a --record run writes: the seed, rate, world, vehicle and every control frame.
  Recording recording() const;
  /// How long the run took.
  const RunTimings& timings() const { return timings_; }
  /// Events seen so far.
  int eventCount() const { return event_count_; }
  /// The renderer, when the run draws.
  Renderer* renderer() { return renderer_.get(); }
  /// The WAV being written, when asked for.
  WavRecorder* wav() { return wav_.get(); }

 private:
  Session(const AppOptions& options, Scenario scenario);
  Status openViews(const AppPaths& paths);
  Status openSound(const AppPaths& paths);
  void stepOnce(const ControlFrame& control);
  void present(bool draw);
  void runWindowed();
  void runHeadless();

  AppOptions options_;
  Scenario scenario_;
  std::string scenario_path_;
  std::optional<Recording> replay_;
  Recording recording_;
  SimulationDef def_;
  uint64_t steps_ = 0;
  bool windowed_ = false;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<Autopilot> driver_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<ControlInput> input_;
  std::unique_ptr<AudioEngine> audio_;
  std::unique_ptr<WavRecorder> wav_;
  double operator_ground_ = 0.0;

  HudState hud_;
  std::vector<ControlFrame> recorded_;
  std::vector<Event> frame_events_;  ///< events of the steps since the last view update
  uint32_t frame_buttons_ = 0;       ///< buttons pressed since the last view update
  double audio_time_ = 0.0;
  int event_count_ = 0;
  bool quit_ = false;
  RunTimings timings_;
};

}  // namespace rcvsim
