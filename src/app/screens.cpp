#include "screens.h"

#include "attempt.h"

#include <algorithm>
#include <cstdio>

#include "rcvsim/core/log.h"
#include "rcvsim/input/controls_legend.h"
#include "rcvsim/render/view_pose.h"

namespace rcvsim {

namespace {

using Clock = std::chrono::steady_clock;
const Clock::time_point kProcessStart = Clock::now();

double secondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// the light and fog of an environment; north is +y, east +x
SceneLight lightOf(const EnvironmentSettings& env) {
  const Daylight day = daylightFor(env);
  SceneLight light;
  light.sun_direction = day.sun_direction;
  light.sun_colour = day.sun_colour;
  light.sky_colour = day.sky_colour;
  light.fog_colour = day.fog_colour;
  // exponential fog hides 98 % of a surface where exp(-density d) = 0.02; a scenario's fog
  // only ever thickens the renderer's own haze
  if (env.fog_density > 0) light.fog_distance = std::min(light.fog_distance, 3.9 / env.fog_density);
  return light;
}

// how far a plan of the ground sees (m): the largest scenario's ground and then some
constexpr double kClearAirM = 5000.0;

// the scenario's light, fog and camera resolution
void applyScenarioLook(const Scenario& scenario, RendererSettings& settings) {
  settings.light = lightOf(scenario.environment);
  settings.camera_width =
      settings.width / (kCameraSlotsAcross * scenario.cameras.resolution_divisor);
  settings.camera_height = settings.camera_width * settings.height / settings.width;
}

// the controls of one device as the briefing lists them
std::vector<LegendRow> legendRows(const InputConfig& config, ControlDevice device) {
  std::vector<LegendRow> rows;
  for (auto& [action, controls] : controlsLegend(config, device))
    rows.push_back({action, controls});
  return rows;
}

// the first control of `action` on `device`, as the legend names it
std::string controlOf(const InputConfig& config, ControlDevice device, Action action) {
  const std::string label(actionLabel(action));
  for (auto& [name, controls] : controlsLegend(config, device))
    if (name == label) return controls.substr(0, controls.find(" / "));
  return "?";
}

}  // namespace

Result<std::unique_ptr<Renderer>> openRenderer(GlContext& context, const AppOptions& options,
                                               const AppPaths& paths, const Scenario& scenario,
                                               const Simulation& sim, bool clear_air) {
  RendererSettings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.assets_dir = paths.assets + "/models";
  applyScenarioLook(scenario, settings);
  if (clear_air) settings.light.fog_distance = settings.main_view_far = kClearAirM;
  applyQuality(settings, options.quality);
  const SimulationDef& def = sim.def();
  return Renderer::create(context, settings, sim.terrain(), def.vehicle,
                          {sim.model(), def.surfaces, sim.plants(), def.wind});
}

Result<Display> openDisplay(const AppOptions& options, const AppPaths& paths, bool windowed,
                            const std::optional<InputConfig>& bindings, const std::string& title) {
  Display display;
  Result<std::unique_ptr<GlContext>> made =
      windowed ? createWindowContext(title, options.width, options.height, true)
               : createHeadlessContext();
  if (!made) return made.errors();
  display.context = std::move(made).value();
  Result<std::unique_ptr<UiLayer>> ui = UiLayer::create({options.height});
  if (!ui) return ui.errors();
  display.ui = std::move(ui).value();
  if (bindings) {
    SDL_InitSubSystem(SDL_INIT_GAMECONTROLLER);
    // SDL does not announce a joystick again once it has a mapping: mappings go first
    loadGamepadMappings(paths.assets + "/input/gamecontrollerdb.txt");
    display.input = std::make_unique<ControlInput>(*bindings);
  }
  return display;
}

Result<std::unique_ptr<Screens>> Screens::open(const AppOptions& options, const AppPaths& paths,
                                               const Scenario& scenario, bool windowed,
                                               const std::optional<InputConfig>& bindings,
                                               const std::string& driver, Display* reuse) {
  std::unique_ptr<Screens> screens(new Screens(options, scenario, driver));
  screens->bindings_ = bindings;
  screens->hud_.active_view = startView(scenario);
  if (options.no_render) return screens;
  const std::string title = "rcvsim - " + scenario.name;
  if (reuse && reuse->context) {
    if (windowed) SDL_SetWindowTitle(SDL_GL_GetCurrentWindow(), title.c_str());
    screens->take(std::move(*reuse));
    return screens;
  }
  Result<Display> display = openDisplay(options, paths, windowed, bindings, title);
  if (!display) return display.errors();
  screens->take(std::move(display).value());
  return screens;
}

void Screens::take(Display display) {
  context_ = std::move(display.context);
  ui_ = std::move(display.ui);
  input_ = std::move(display.input);
  launcher_ = display.launcher;
  back_label_ = display.back_label;
  training_ = std::make_unique<TrainingUi>(sessionInfo());
}

Display Screens::release() {
  // what draws with the context goes first; the window itself stays open
  renderer_.reset();
  training_.reset();
  wav_.reset();
  audio_.reset();
  return {std::move(context_), std::move(ui_), std::move(input_), launcher_, back_label_};
}

Screens::~Screens() {
  // the renderer and the UI layer use the GL context, so they go before it
  renderer_.reset();
  ui_.reset();
}

SessionInfo Screens::sessionInfo() const {
  SessionInfo info;
  info.name = scenario_.name;
  info.description = scenario_.description;
  const SimulationDef& def = scenario_.sim;
  for (const PropDef& p : def.props) info.prop_names.push_back(p.name);
  info.tip_roll_deg = def.vehicle.tipOverRollDeg();
  info.tip_pitch_deg = def.vehicle.tipOverPitchDeg();
  info.device = driver_.empty() ? "keyboard" : driver_;
  if (launcher_) info.quit_label = back_label_, info.quit_closes_app = false;
  // a window's attempts keep their reports, and the notes go with them; a replay's are not new
  info.can_take_notes = bindings_.has_value() && driver_ != "replay";
  if (bindings_) {
    const bool pad = input_ && input_->connectedGamepads() > 0;
    const ControlDevice device = pad ? ControlDevice::Gamepad : ControlDevice::Keyboard;
    info.controls = legendRows(*bindings_, device);
    if (driver_.empty() && input_) info.device = input_->deviceName();
    info.start_control = pad ? "A" : "Enter";
    if (driver_ != "review") info.pause_control = controlOf(*bindings_, device, Action::Pause);
    info.tow_control = controlOf(*bindings_, device, Action::Tow);
    info.carry_control = controlOf(*bindings_, device, Action::Carry);
  }
  return info;
}

void Screens::deviceChanged() {
  if (!training_) return;
  const SessionInfo info = sessionInfo();
  training_->setDevice(info.device, info.controls);
}

void Screens::newAttempt() {
  audio_time_ = 0;
  showWeather(std::nullopt);
  hud_.active_view = startView(scenario_);
  if (training_) training_->reset();
}

void Screens::drawLoading(const std::string& stage, double fraction) {
  if (!context_ || !ui_ || !training_) return;
  int w = options_.width, h = options_.height;
  context_->drawableSize(w, h);
  ui_->beginFrame(w, h, 0.04, {});
  training_->drawLoading(stage, fraction, w, h);
  ui_->present(*context_);
}

Status Screens::openViews(const AppPaths& paths, const Simulation& sim) {
  const Vec3& op = RendererSettings{}.views.operator_position;
  operator_ground_ = sim.terrain().heightAt(op.x(), op.y());
  if (!context_) return Ok{};
  drawLoading("the views", 0.95);
  Result<std::unique_ptr<Renderer>> built =
      openRenderer(*context_, options_, paths, scenario_, sim);
  if (!built) return built.errors();
  renderer_ = std::move(built).value();
  if (!options_.quiet) std::printf("rendering with %s\n", context_->rendererName().c_str());
  return Ok{};
}

Status Screens::openSound(const AppPaths& paths) {
  const bool windowed = input_ != nullptr;
  if (!windowed && !options_.audio_wav_path) return Ok{};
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

void trackPointer(const SDL_Event& event, const GlContext* context, int width, int height,
                  UiInput& input) {
  // the pointer in HUD pixels: the frame is stretched over the window's drawable
  int w = width, h = height;
  if (context) context->drawableSize(w, h);
  const float sx = float(width) / float(std::max(1, w));
  const float sy = float(height) / float(std::max(1, h));
  if (event.type == SDL_MOUSEMOTION) {
    input.pointer_x = float(event.motion.x) * sx;
    input.pointer_y = float(event.motion.y) * sy;
  } else if (event.type == SDL_MOUSEBUTTONDOWN || event.type == SDL_MOUSEBUTTONUP) {
    input.pointer_x = float(event.button.x) * sx;
    input.pointer_y = float(event.button.y) * sy;
    if (event.button.button != SDL_BUTTON_LEFT) return;
    if (event.type == SDL_MOUSEBUTTONDOWN) {
      input.pointer_down = input.pressed_this_frame = true;
    } else if (input.pressed_this_frame) {
      // a click quicker than a frame (a tap, xdotool's click): held for the next UI frame
      input.release_pending = true;
    } else {
      input.pointer_down = false;
    }
  }
}

void pointerFramed(UiInput& input) {
  input.pressed_this_frame = false;
  if (input.release_pending) input.pointer_down = input.release_pending = false;
}

void Screens::trackPointer(const SDL_Event& event) {
  rcvsim::trackPointer(event, context_.get(), options_.width, options_.height, ui_input_);
}

void Screens::showWeather(const std::optional<WeatherChange>& weather) {
  if (!renderer_) return;
  const auto same = [](const std::optional<WeatherChange>& a,
                       const std::optional<WeatherChange>& b) {
    return a.has_value() == b.has_value() &&
           (!a || (a->fog_density == b->fog_density && a->time_of_day_h == b->time_of_day_h));
  };
  if (same(weather, weather_shown_)) return;
  weather_shown_ = weather;
  EnvironmentSettings env = scenario_.environment;
  if (weather) {
    env.fog_density = weather->fog_density;
    env.time_of_day_h = weather->time_of_day_h;
  }
  if (Status lit = renderer_->setLight(lightOf(env)); !lit)
    logWarning("the new weather cannot be shown: " + lit.describeErrors());
}

void Screens::hear(const SimSnapshot& snapshot, std::span<const Event> events, uint32_t buttons,
                   double time, const TrackedVehicleSettings& vehicle) {
  for (const Event& e : events)
    if (const auto* changed = e.get<WeatherChangedData>()) showWeather(changed->weather);
  if (training_) training_->takeEvents({events.begin(), events.end()}, snapshot);
  if (!audio_) return;
  const double dt = time - audio_time_;
  audio_time_ = time;
  audio_->handleButtons(buttons);
  const ViewPose view = viewPose(hud_.active_view, snapshot.vehicle.chassis, vehicle.cameras,
                                 RendererSettings{}.views, operator_ground_);
  audio_->update(snapshot, {events.begin(), events.end()}, {view.eye, view.orientation()}, dt);
  if (wav_) wav_->append(audio_->renderLoopbackFor(dt));
}

UiChoice Screens::present(SessionPhase phase, const SimSnapshot& snapshot,
                          const AttemptFigures& figures,
                          std::optional<InstructorCommand>* instructor_command) {
  if (!renderer_) return UiChoice::None;
  const Clock::time_point start = Clock::now();
  UiChoice choice = UiChoice::None;
  if (ui_ && training_) {
    const double dt =
        timings_.frame_ms.empty() ? 1.0 / 60 : secondsBetween(last_frame_clock_, start);
    ui_->beginFrame(options_.width, options_.height, dt, ui_input_);
    pointerFramed(ui_input_);
    choice = training_->draw(phase, snapshot, renderer_->layout(), ui_input_, figures);
    // the vehicle's cameras lead the renderer's view names (hud.h)
    const auto cameras =
        std::span(renderer_->viewNames()).first(scenario_.sim.vehicle.cameras.size());
    std::optional<LinkCommand> command =
        instructor_.draw(snapshot.link, cameras, renderer_->layout());
    if (instructor_command && command) *instructor_command = *command;
  }
  last_frame_clock_ = start;
  renderer_->render(snapshot, hud_, ui_.get());
  renderer_->finish();
  timings_.frame_ms.push_back(1000 * secondsBetween(start, Clock::now()));
  if (timings_.frame_ms.size() == 1)
    timings_.first_frame_s = secondsBetween(kProcessStart, Clock::now());
  ui_input_.up = ui_input_.down = ui_input_.confirm = ui_input_.back = false;
  return choice;
}

}  // namespace rcvsim
