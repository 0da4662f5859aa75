// rcvsim: the simulator's entry point. It drives the default world with the operator's input
// in a window, or headless with an autopilot or a recording, and prints a summary with the
// state hash. Physics runs at its fixed rate; frames are drawn from snapshots in between.
#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>

#include "options.h"
#include "rcvsim/audio/audio_engine.h"
#include "rcvsim/audio/wav.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/input/bindings.h"
#include "rcvsim/input/control_input.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

namespace {

const auto kProcessStart = std::chrono::steady_clock::now();

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// peak resident memory from the kernel's own bookkeeping (kB in /proc/self/status)
double peakRssMb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

std::string assetsDir() {
  if (const char* assets = std::getenv("RCVSIM_ASSETS")) return assets;
  return RCVSIM_ASSETS_DIR;
}

int printErrors(const std::vector<Error>& errors) {
  for (const Error& e : errors) std::fprintf(stderr, "rcvsim: %s\n", e.describe().c_str());
  return 2;
}

// replays recorded frames in order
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

Status writeJson(const std::string& path, const Simulation& sim, const Pose& pose, int events,
                 double median_frame_ms) {
  std::ofstream out(path);
  out.precision(17);
  out << "{\n  \"distance_m\": " << sim.distanceTravelled() << ",\n  \"state_hash\": \""
      << hashToHex(sim.stateHash()) << "\",\n  \"seconds\": " << sim.time()
      << ",\n  \"steps\": " << sim.stepCount()
      << ",\n  \"final_pose\": {\"x\": " << pose.position.x() << ", \"y\": " << pose.position.y()
      << ", \"z\": " << pose.position.z() << ", \"yaw_deg\": " << pose.yaw() * 180 / M_PI
      << "},\n  \"stability_resets\": " << sim.stabilityResets() << ",\n  \"events\": " << events
      << ",\n  \"median_frame_ms\": " << median_frame_ms << "\n}\n";
  if (!out) return Error{path, 0, 0, "", "cannot write JSON summary"};
  return Ok{};
}

Result<std::unique_ptr<Autopilot>> makeDriver(const std::string& autopilot,
                                              const std::optional<Recording>& replay) {
  if (replay) return std::unique_ptr<Autopilot>(new RecordedDriver(replay->frames));
  if (autopilot.empty()) return std::unique_ptr<Autopilot>();  // the operator drives
  if (autopilot == "flipflop") return std::unique_ptr<Autopilot>(new FlipFlopAutopilot());
  if (autopilot == "none") return std::unique_ptr<Autopilot>(new IdleAutopilot());
  Result<ScriptedAutopilot> script = ScriptedAutopilot::load(autopilot.substr(7));
  if (!script) return script.errors();
  return std::unique_ptr<Autopilot>(new ScriptedAutopilot(std::move(script).value()));
}

// where the active view looks from: the listener of the sound follows it
Pose activeViewPose(const SimSnapshot& snapshot, const HudState& hud,
                    const TrackedVehicleSettings& vehicle) {
  const Pose chassis = snapshot.vehicle.chassis;
  const int cameras = int(vehicle.cameras.size());
  if (hud.active_view < cameras) {
    const CameraMount& mount = vehicle.cameras[size_t(hud.active_view)];
    return {chassis.transformPoint(mount.position),
            chassis.orientation * yawRotation(-mount.yaw_deg * M_PI / 180)};
  }
  const RendererSettings defaults;
  const Quat heading = yawRotation(chassis.yaw());
  if (hud.active_view == thirdPersonView(cameras))
    return {chassis.position + heading * defaults.third_person_offset, heading};
  return {defaults.operator_position + Vec3(0, 0, 1.7), heading};
}

// the scenario's light, fog and camera resolution; north is +y, east +x
void applyScenarioLook(const Scenario& scenario, RendererSettings& settings) {
  const EnvironmentSettings& env = scenario.environment;
  const Daylight light = daylightFor(env);
  settings.sun_direction = light.sun_direction;
  settings.sun_colour = light.sun_colour;
  settings.sky_colour = light.sky_colour;
  settings.fog_colour = light.fog_colour;
  // exponential fog hides 98 % of a surface where exp(-density d) = 0.02; a scenario's fog
  // only ever thickens the renderer's own haze
  if (env.fog_density > 0)
    settings.fog_distance = std::min(settings.fog_distance, 3.9 / env.fog_density);
  settings.camera_width = settings.width / (5 * scenario.cameras.resolution_divisor);
  settings.camera_height = settings.camera_width * settings.height / settings.width;
}

// the view the scenario starts on, by camera name
int startView(const Scenario& scenario, const TrackedVehicleSettings& vehicle, int fallback) {
  for (size_t i = 0; i < vehicle.cameras.size(); ++i)
    if (vehicle.cameras[i].name == scenario.cameras.active) return int(i);
  return fallback;
}

int checkScenarios(const std::vector<std::string>& paths) {
  int failed = 0;
  for (const std::string& path : paths) {
    Result<Scenario> scenario = loadScenario(path, assetsDir());
    if (scenario) {
      std::printf("ok      %s (%s)\n", path.c_str(), scenario->name.c_str());
    } else {
      ++failed;
      std::printf("invalid %s\n", path.c_str());
      printErrors(scenario.errors());
    }
  }
  std::printf("%zu checked, %d invalid\n", paths.size(), failed);
  return failed ? 1 : 0;
}

int run(const AppOptions& options) {
  std::optional<Recording> replay;
  if (options.replay_path) {
    Result<Recording> loaded = readRecording(*options.replay_path);
    if (!loaded) return printErrors(loaded.errors());
    replay = std::move(loaded).value();
  }
  Recording recording = replay.value_or(Recording{});
  if (!replay) {
    recording.seed = options.seed;
    recording.step_hz = options.step_hz;
    recording.vehicle = options.vehicle_path;
  }

  // the run's world, vehicle, props and objectives come from a scenario file
  const std::string scenario_path =
      replay ? replay->world
             : (options.scenario_path.empty()
                    ? std::string(RCVSIM_SOURCE_DIR) + "/scenarios/training_yard.toml"
                    : options.scenario_path);
  Result<Scenario> scenario = loadScenario(scenario_path, assetsDir());
  if (!scenario) return printErrors(scenario.errors());
  SimulationDef def = scenario->sim;
  if (!replay) recording.world = scenario_path;
  def.seed = replay || options.seed_given ? recording.seed : def.seed;
  recording.seed = def.seed;
  def.step_hz = recording.step_hz;
  if (!recording.vehicle.empty()) {
    Result<TrackedVehicleSettings> vehicle = loadVehicleSettings(recording.vehicle);
    if (!vehicle) return printErrors(vehicle.errors());
    def.vehicle = vehicle.value();
  }
  if (!options.quiet)
    std::printf("scenario     %s (%s)\n", scenario->name.c_str(), scenario_path.c_str());

  // in a window with no autopilot the operator drives; without a window an autopilot must
  const bool windowed = !options.headless && !options.no_render;
  const std::string autopilot =
      options.autopilot.empty() && !windowed ? "flipflop" : options.autopilot;
  Result<std::unique_ptr<Autopilot>> made_driver = makeDriver(autopilot, replay);
  if (!made_driver) return printErrors(made_driver.errors());
  std::unique_ptr<Autopilot> driver = std::move(made_driver).value();

  Result<std::unique_ptr<Simulation>> created = Simulation::create(def);
  if (!created) return printErrors(created.errors());
  Simulation& sim = *created.value();

  // the view side: a window, or EGL with no display; the renderer only ever sees snapshots
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<ControlInput> input;
  if (!options.no_render) {
    Result<std::unique_ptr<GlContext>> made =
        windowed ? createWindowContext("rcvsim", options.width, options.height, true)
                 : createHeadlessContext();
    if (!made) return printErrors(made.errors());
    context = std::move(made).value();
    RendererSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.assets_dir = assetsDir() + "/models";
    applyScenarioLook(scenario.value(), settings);
    Result<std::unique_ptr<Renderer>> built = Renderer::create(
        *context, settings, sim.terrain(), def.vehicle, {def.surfaces, sim.plants(), def.wind});
    if (!built) return printErrors(built.errors());
    renderer = std::move(built).value();
    if (!options.quiet) std::printf("rendering with %s\n", context->rendererName().c_str());
  }
  if (windowed && !driver) {
    SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER);
    Result<InputConfig> bindings = loadInputConfig(assetsDir() + "/input/bindings.toml");
    if (!bindings) return printErrors(bindings.errors());
    input = std::make_unique<ControlInput>(bindings.value());
  }

  // sound: a device in a window (none available: one warning, then silence); headless only when
  // asked to write what the listener heard
  std::unique_ptr<AudioEngine> audio;
  std::unique_ptr<WavRecorder> wav;
  if (windowed || options.audio_wav_path) {
    AudioSettings settings;
    settings.sounds_dir = assetsDir() + "/sounds";
    settings.output = options.audio_wav_path ? AudioOutput::Loopback : AudioOutput::Device;
    settings.volume = options.volume;
    settings.muted = options.mute;
    Result<std::unique_ptr<AudioEngine>> engine = AudioEngine::create(settings);
    if (engine) {
      audio = std::move(engine).value();
    } else if (options.audio_wav_path) {
      return printErrors(engine.errors());
    } else {
      std::fprintf(stderr, "rcvsim: warning: %s\n", engine.errors()[0].message.c_str());
    }
    if (options.audio_wav_path) {
      Result<std::unique_ptr<WavRecorder>> recorder =
          WavRecorder::open(*options.audio_wav_path, audio->sampleRate());
      if (!recorder) return printErrors(recorder.errors());
      wav = std::move(recorder).value();
    }
  }

  const uint64_t steps = replay
                             ? replay->frames.size()
                             : static_cast<uint64_t>(std::llround(options.seconds * def.step_hz));
  HudState hud;
  hud.active_view = startView(scenario.value(), def.vehicle, hud.active_view);
  const int views = viewCount(int(def.vehicle.cameras.size()));
  std::vector<ControlFrame> recorded;
  std::vector<Event> frame_events;
  std::vector<double> frame_ms;
  double first_frame_s = 0;
  int event_count = 0;
  bool quit = false;
  uint32_t frame_buttons = 0;  // buttons pressed since the last view update
  auto stepOnce = [&](const ControlFrame& control) {
    if (options.record_path) recorded.push_back(control);
    applyHudButtons(hud, control.buttons, views);
    frame_buttons |= control.buttons;
    quit |= (control.buttons & kButtonQuit) != 0;
    sim.step(control);
    for (Event& e : sim.takeEvents()) {
      ++event_count;
      if (!options.quiet)
        std::printf("[t=%7.3f] %s: %s\n", e.time, eventKindName(e.kind), e.detail.c_str());
      frame_events.push_back(std::move(e));
    }
  };
  double audio_time = 0;
  // one view update: the sound heard since the last one, then (when rendering) a frame
  auto present = [&](bool draw) {
    SimSnapshot snapshot = sim.snapshot();
    snapshot.events = std::exchange(frame_events, {});
    if (audio) {
      const double dt = sim.time() - audio_time;
      audio_time = sim.time();
      audio->handleButtons(std::exchange(frame_buttons, 0));
      audio->update(snapshot, activeViewPose(snapshot, hud, def.vehicle), dt);
      if (wav) wav->append(audio->renderLoopbackFor(dt));
    }
    if (!draw) return;
    const auto start = std::chrono::steady_clock::now();
    renderer->render(snapshot, hud);
    renderer->finish();
    frame_ms.push_back(1000 * secondsSince(start));
    if (frame_ms.size() == 1) first_frame_s = secondsSince(kProcessStart);
  };

  const auto wall_start = std::chrono::steady_clock::now();
  if (windowed) {
    // real time: as many fixed steps as the wall clock asks for, then one frame
    auto last = std::chrono::steady_clock::now();
    double pending = 0;
    while (!quit && sim.stepCount() < steps) {
      SDL_Event event;
      while (SDL_PollEvent(&event)) {
        if (input && input->handleEvent(event)) continue;
        quit |= event.type == SDL_QUIT;
      }
      const auto now = std::chrono::steady_clock::now();
      pending = std::min(pending + std::chrono::duration<double>(now - last).count(), 0.25);
      last = now;
      for (; pending >= sim.stepSeconds() && sim.stepCount() < steps; pending -= sim.stepSeconds())
        stepOnce(input ? input->frame(sim.stepSeconds()) : driver->next(sim.time()));
      present(true);
    }
  } else {
    const auto steps_per_frame = std::max<uint64_t>(1, std::llround(def.step_hz / options.fps));
    // a headless run ends with the scenario's result, or at --seconds
    while (sim.stepCount() < steps && (replay || sim.runState() == RunState::Running)) {
      stepOnce(driver->next(sim.time()));
      if (sim.stepCount() % steps_per_frame == 0 || sim.stepCount() == steps ||
          sim.runState() != RunState::Running)
        present(renderer != nullptr);
    }
  }
  const double wall = secondsSince(wall_start);

  const Pose pose = sim.vehicle().chassisPose();
  const uint64_t hash = sim.stateHash();
  std::vector<double> sorted = frame_ms;
  std::sort(sorted.begin(), sorted.end());
  const double median_ms = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  std::printf("rcvsim: %.2f s simulated in %llu steps of 1/%g s (%.2f s wall, %.1fx real time)\n",
              sim.time(), static_cast<unsigned long long>(sim.stepCount()), def.step_hz, wall,
              wall > 0 ? sim.time() / wall : 0.0);
  std::printf("distance_m   %.3f\n", sim.distanceTravelled());
  std::printf("final_pose   x %.3f  y %.3f  z %.3f  yaw %.1f deg\n", pose.position.x(),
              pose.position.y(), pose.position.z(), pose.yaw() * 180 / M_PI);
  std::printf("resets       %d\n", sim.stabilityResets());
  std::printf("state_hash   %s\n", hashToHex(hash).c_str());
  if (!sorted.empty())
    std::printf(
        "frames       %zu at %dx%d: median %.2f ms, p90 %.2f ms; first frame %.2f s "
        "after start\n",
        sorted.size(), options.width, options.height, median_ms, sorted[sorted.size() * 9 / 10],
        first_frame_s);
  std::printf("peak_rss_mb  %.0f\n", peakRssMb());
  static const char* kRunStates[] = {"running (time up before the objectives were settled)",
                                     "success", "failure", "time-out"};
  std::printf("result       %s\n", kRunStates[int(sim.runState())]);
  for (const ObjectiveSnapshot& o : sim.snapshot().objectives)
    std::printf("  [%s] %s\n",
                o.done     ? "done"
                : o.failed ? "FAILED"
                           : "    ",
                o.description.c_str());
  if (wav) {
    if (Status s = wav->finish(); !s) return printErrors(s.errors());
    std::printf("audio        %s\n", options.audio_wav_path->c_str());
  }

  if (options.screenshot_path) {
    if (Status s = writePng(*options.screenshot_path, renderer->readFramebuffer()); !s)
      return printErrors(s.errors());
    std::printf("screenshot   %s\n", options.screenshot_path->c_str());
  }
  if (options.json_path)
    if (Status s = writeJson(*options.json_path, sim, pose, event_count, median_ms); !s)
      return printErrors(s.errors());
  if (options.record_path) {
    recording.frames = std::move(recorded);
    recording.final_hash = hash;
    if (Status s = writeRecording(*options.record_path, recording); !s)
      return printErrors(s.errors());
    std::printf("recorded     %zu frames to %s\n", recording.frames.size(),
                options.record_path->c_str());
  }
  if (replay && hash != replay->final_hash) {
    std::fprintf(stderr, "rcvsim: replay diverged: state hash %s, recording says %s\n",
                 hashToHex(hash).c_str(), hashToHex(replay->final_hash).c_str());
    return 1;
  }
  if (replay) std::printf("replay       matches the recorded state hash\n");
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
  if (!options->check_paths.empty()) return rcvsim::checkScenarios(options->check_paths);
  return rcvsim::run(options.value());
}
