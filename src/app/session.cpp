#include "session.h"

#include <SDL.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "rcvsim/core/log.h"
#include "rcvsim/render/view_pose.h"

namespace rcvsim {

namespace {

using Clock = std::chrono::steady_clock;
const Clock::time_point kProcessStart = Clock::now();

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// a real-time loop catches up at most this much simulated time after a stall (s)
constexpr double kMaxCatchUp = 0.25;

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
  settings.camera_width =
      settings.width / (kCameraSlotsAcross * scenario.cameras.resolution_divisor);
  settings.camera_height = settings.camera_width * settings.height / settings.width;
}

// the view the scenario starts on, by camera name
int startView(const Scenario& scenario, const TrackedVehicleSettings& vehicle, int fallback) {
  for (size_t i = 0; i < vehicle.cameras.size(); ++i)
    if (vehicle.cameras[i].name == scenario.cameras.active) return int(i);
  return fallback;
}

}  // namespace

Session::Session(const AppOptions& options, Scenario scenario)
    : options_(options), scenario_(std::move(scenario)) {}

Session::~Session() = default;

Result<std::unique_ptr<Session>> Session::create(const AppOptions& options, const AppPaths& paths) {
  std::optional<Recording> replay;
  if (options.replay_path) {
    Result<Recording> loaded = readRecording(*options.replay_path);
    if (!loaded) return loaded.errors();
    replay = std::move(loaded).value();
  }
  // the run's world, vehicle, props and objectives come from a scenario file
  const std::string scenario_path =
      replay ? replay->world
             : (options.scenario_path.empty() ? paths.defaultScenario() : options.scenario_path);
  Result<Scenario> scenario = loadScenario(scenario_path, paths.assets);
  if (!scenario) return scenario.errors();
  std::unique_ptr<Session> session(new Session(options, std::move(scenario).value()));
  Session& s = *session;
  s.scenario_path_ = scenario_path;
  s.replay_ = std::move(replay);
  s.recording_ = s.replay_.value_or(Recording{});
  if (!s.replay_) {
    s.recording_.seed = options.seed;
    s.recording_.step_hz = options.step_hz;
    s.recording_.vehicle = options.vehicle_path;
    s.recording_.world = scenario_path;
  }
  s.def_ = s.scenario_.sim;
  s.def_.seed = s.replay_ || options.seed_given ? s.recording_.seed : s.def_.seed;
  s.recording_.seed = s.def_.seed;
  s.def_.step_hz = s.recording_.step_hz;
  if (!s.recording_.vehicle.empty()) {
    Result<TrackedVehicleSettings> vehicle = loadVehicleSettings(s.recording_.vehicle);
    if (!vehicle) return vehicle.errors();
    s.def_.vehicle = vehicle.value();
  }
  if (!options.quiet)
    std::printf("scenario     %s (%s)\n", s.scenario_.name.c_str(), scenario_path.c_str());

  // in a window with no autopilot the operator drives; without a window an autopilot must
  s.windowed_ = !options.headless && !options.no_render;
  const std::string autopilot =
      options.autopilot.empty() && !s.windowed_ ? "flipflop" : options.autopilot;
  Result<std::unique_ptr<Autopilot>> driver = makeDriver(autopilot, s.replay_);
  if (!driver) return driver.errors();
  s.driver_ = std::move(driver).value();
  Result<std::unique_ptr<Simulation>> sim = Simulation::create(s.def_);
  if (!sim) return sim.errors();
  s.sim_ = std::move(sim).value();
  const Vec3& op = RendererSettings{}.views.operator_position;
  s.operator_ground_ = s.sim_->terrain().heightAt(op.x(), op.y());
  if (Status views = s.openViews(paths); !views) return views.errors();
  if (Status sound = s.openSound(paths); !sound) return sound.errors();
  s.steps_ = s.replay_ ? s.replay_->frames.size()
                       : static_cast<uint64_t>(std::llround(options.seconds * s.def_.step_hz));
  s.hud_.active_view = startView(s.scenario_, s.def_.vehicle, s.hud_.active_view);
  return session;
}

// the view side: a window, or EGL with no display; the renderer only ever sees snapshots
Status Session::openViews(const AppPaths& paths) {
  if (!options_.no_render) {
    Result<std::unique_ptr<GlContext>> made =
        windowed_ ? createWindowContext("rcvsim", options_.width, options_.height, true)
                  : createHeadlessContext();
    if (!made) return made.errors();
    context_ = std::move(made).value();
    RendererSettings settings;
    settings.width = options_.width;
    settings.height = options_.height;
    settings.assets_dir = paths.assets + "/models";
    applyScenarioLook(scenario_, settings);
    Result<std::unique_ptr<Renderer>> built =
        Renderer::create(*context_, settings, sim_->terrain(), def_.vehicle,
                         {sim_->model(), def_.surfaces, sim_->plants(), def_.wind});
    if (!built) return built.errors();
    renderer_ = std::move(built).value();
    if (!options_.quiet) std::printf("rendering with %s\n", context_->rendererName().c_str());
  }
  if (windowed_ && !driver_) {
    SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER);
    Result<InputConfig> bindings = loadInputConfig(paths.assets + "/input/bindings.toml");
    if (!bindings) return bindings.errors();
    input_ = std::make_unique<ControlInput>(bindings.value());
  }
  return Ok{};
}

// sound: a device in a window (none available: one warning, then silence); headless only when
// asked to write what the listener heard
Status Session::openSound(const AppPaths& paths) {
  if (!windowed_ && !options_.audio_wav_path) return Ok{};
  AudioSettings settings;
  settings.sounds_dir = paths.assets + "/sounds";
  settings.output = options_.audio_wav_path ? AudioOutput::Loopback : AudioOutput::Device;
  settings.volume = options_.volume;
  settings.muted = options_.mute;
  Result<std::unique_ptr<AudioEngine>> engine = AudioEngine::create(settings);
  if (!engine) {
    if (options_.audio_wav_path) return engine.errors();
    logWarning(engine.errors()[0].message);
    return Ok{};
  }
  audio_ = std::move(engine).value();
  if (!options_.audio_wav_path) return Ok{};
  Result<std::unique_ptr<WavRecorder>> recorder =
      WavRecorder::open(*options_.audio_wav_path, audio_->sampleRate());
  if (!recorder) return recorder.errors();
  wav_ = std::move(recorder).value();
  return Ok{};
}

Recording Session::recording() const {
  Recording r = recording_;
  r.frames = recorded_;
  r.final_hash = sim_->stateHash();
  return r;
}

void Session::stepOnce(const ControlFrame& control) {
  if (options_.record_path) recorded_.push_back(control);
  const int views = viewCount(int(def_.vehicle.cameras.size()));
  applyHudButtons(hud_, control.buttons, views);
  frame_buttons_ |= control.buttons;
  quit_ |= (control.buttons & kButtonQuit) != 0;
  sim_->step(control);
  for (const Event& e : sim_->events()) {
    ++event_count_;
    if (!options_.quiet)
      std::printf("[t=%7.3f] %s: %s\n", e.time, eventKindName(e.kind),
                  describeEvent(e, def_).c_str());
    frame_events_.push_back(e);
  }
}

// one view update: the sound heard since the last one, then (when rendering) a frame
void Session::present(bool draw) {
  const SimSnapshot snapshot = sim_->snapshot();
  if (audio_) {
    const double dt = sim_->time() - audio_time_;
    audio_time_ = sim_->time();
    audio_->handleButtons(std::exchange(frame_buttons_, 0));
    const ViewPose view = viewPose(hud_.active_view, snapshot.vehicle.chassis, def_.vehicle.cameras,
                                   RendererSettings{}.views, operator_ground_);
    audio_->update(snapshot, frame_events_, {view.eye, view.orientation()}, dt);
    if (wav_) wav_->append(audio_->renderLoopbackFor(dt));
  }
  frame_events_.clear();
  if (!draw) return;
  const Clock::time_point start = Clock::now();
  renderer_->render(snapshot, hud_);
  renderer_->finish();
  timings_.frame_ms.push_back(1000 * secondsSince(start));
  if (timings_.frame_ms.size() == 1) timings_.first_frame_s = secondsSince(kProcessStart);
}

// real time: as many fixed steps as the wall clock asks for, then one frame
void Session::runWindowed() {
  Clock::time_point last = Clock::now();
  double pending = 0;
  while (!quit_ && sim_->stepCount() < steps_) {
    SDL_Event event;
    while (SDL_PollEvent(&event)) {
      if (input_ && input_->handleEvent(event)) continue;
      quit_ |= event.type == SDL_QUIT;
    }
    const Clock::time_point now = Clock::now();
    pending = std::min(pending + std::chrono::duration<double>(now - last).count(), kMaxCatchUp);
    last = now;
    for (; pending >= sim_->stepSeconds() && sim_->stepCount() < steps_;
         pending -= sim_->stepSeconds())
      stepOnce(input_ ? input_->frame(sim_->stepSeconds()) : driver_->next(sim_->time()));
    present(true);
  }
}

// as fast as it goes; a headless run ends with the scenario's result, or at --seconds
void Session::runHeadless() {
  const auto steps_per_frame = std::max<uint64_t>(1, std::llround(def_.step_hz / options_.fps));
  while (sim_->stepCount() < steps_ && (replay_ || sim_->runState() == RunState::Running)) {
    stepOnce(driver_->next(sim_->time()));
    if (sim_->stepCount() % steps_per_frame == 0 || sim_->stepCount() == steps_ ||
        sim_->runState() != RunState::Running)
      present(renderer_ != nullptr);
  }
}

void Session::run() {
  const Clock::time_point start = Clock::now();
  if (windowed_)
    runWindowed();
  else
    runHeadless();
  timings_.wall_s = secondsSince(start);
}

}  // namespace rcvsim
