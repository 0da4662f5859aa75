// What presents a session: the window (or a headless EGL context), the renderer, the training
// layer's screens over the HUD, the trainee's input and the sound. It reads snapshots and the
// tallies attempts give it; it never steps a simulation.
#pragma once

#include <SDL.h>

#include <chrono>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app_paths.h"
#include "options.h"
#include "rcvsim/audio/audio_engine.h"
#include "rcvsim/audio/wav.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/hud/instructor_ui.h"
#include "rcvsim/hud/training_ui.h"
#include "rcvsim/input/control_input.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/render/ui_layer.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {

/// Wall-clock figures of a run.
struct RunTimings {
  double wall_s = 0.0;           ///< seconds the run took
  double first_frame_s = 0.0;    ///< from process start to the first frame drawn
  std::vector<double> frame_ms;  ///< every frame's render time, in order
};

/// The window's own parts, which outlive one session: a launcher hands them to each exercise's
/// screens and takes them back, so the window stays open between exercises.
struct Display {
  std::unique_ptr<GlContext> context;   ///< the window or the headless context
  std::unique_ptr<UiLayer> ui;          ///< Dear ImGui over it
  std::unique_ptr<ControlInput> input;  ///< the trainee's keyboard and gamepads (a window only)
  bool launcher = false;  ///< a launcher's: leaving an exercise goes back to it, not out of rcvsim
  std::string back_label = "Back to the exercises";  ///< the menus' entry that goes back to it
};

/// Opens a window titled `title` (or a headless context), its UI layer and, with bindings, the
/// trainee's input.
Result<Display> openDisplay(const AppOptions& options, const AppPaths& paths, bool windowed,
                            const std::optional<InputConfig>& bindings, const std::string& title);

/// The views of a scenario's simulation in `context`, at the options' size and quality, in the
/// scenario's light; `clear_air` leaves out its fog and the haze (the editor's plan of it,
/// seen from far above).
Result<std::unique_ptr<Renderer>> openRenderer(GlContext& context, const AppOptions& options,
                                               const AppPaths& paths, const Scenario& scenario,
                                               const Simulation& sim, bool clear_air = false);

/// Follows the pointer of a window event into `input`, in the pixels of a `width` x `height`
/// HUD frame stretched over `context`'s drawable.
void trackPointer(const SDL_Event& event, const GlContext* context, int width, int height,
                  UiInput& input);

/// After a UI frame began with `input`: a release that came with its press before that frame
/// takes effect now. ImGui 1.86 reads the button's state once a frame, so a click quicker than
/// a frame would otherwise never reach it.
void pointerFramed(UiInput& input);

/// The presentation of a session.
class Screens {
 public:
  /// Opens a window (titled with the scenario) or a headless context, the UI layer, the
  /// trainee's input (in a window) and the training layer, so a slow build can already show its
  /// progress; no views yet. `no_render` opens nothing. `driver` names who drives for the
  /// screens ("review", "replay", "autopilot"); empty: the trainee, on the device in use.
  static Result<std::unique_ptr<Screens>> open(const AppOptions& options, const AppPaths& paths,
                                               const Scenario& scenario, bool windowed,
                                               const std::optional<InputConfig>& bindings,
                                               const std::string& driver, Display* reuse = nullptr);
  /// Gives the window back (the views and the sound go): the screens draw nothing after it.
  Display release();
  ~Screens();
  Screens(const Screens&) = delete;
  Screens& operator=(const Screens&) = delete;

  /// Builds the renderer for the simulation's world (the views only ever see snapshots).
  Status openViews(const AppPaths& paths, const Simulation& sim);
  /// Opens the sound: a device in a window (none: one warning, then silence); headless only
  /// when a WAV of what the listener heard is asked for.
  Status openSound(const AppPaths& paths);
  /// The training layer's fixed information, from the scenario and the device in use.
  SessionInfo sessionInfo() const;
  /// Tells the training layer the device in use again (a gamepad plugged in or out).
  void deviceChanged();
  /// Starts the screens over for a new attempt: no messages, the scenario's first camera.
  void newAttempt();
  /// Draws the loading screen in a window.
  void drawLoading(const std::string& stage, double fraction);

  /// Takes the pointer out of a window event (in HUD pixels).
  void trackPointer(const SDL_Event& event);
  /// Shows the scenario's light and fog, changed by `weather` when given (an instructor's
  /// weather); showing what is shown already costs nothing.
  void showWeather(const std::optional<WeatherChange>& weather);
  /// The sound heard since the last call: `buttons` (mute), `events`, the listener at the view;
  /// a weather change among the events is shown.
  void hear(const SimSnapshot& snapshot, std::span<const Event> events, uint32_t buttons,
            double time, const TrackedVehicleSettings& vehicle);
  /// One frame of the training layer over the HUD; returns what the trainee chose and, from
  /// the instructor's panel, a link command given this frame.
  UiChoice present(SessionPhase phase, const SimSnapshot& snapshot,
                   const AttemptFigures& figures = {},
                   std::optional<InstructorCommand>* instructor_command = nullptr);

  /// Whether anything is drawn.
  bool draws() const { return renderer_ != nullptr; }
  /// The renderer, once views are open.
  Renderer* renderer() { return renderer_.get(); }
  /// The GL context, when one is open.
  GlContext* context() { return context_.get(); }
  /// The UI layer, when one is open.
  UiLayer* ui() { return ui_.get(); }
  /// The training layer, when one is open.
  TrainingUi* training() { return training_.get(); }
  /// The trainee's input, in a window.
  ControlInput* input() { return input_.get(); }
  /// The sound, when open.
  AudioEngine* audio() { return audio_.get(); }
  /// The WAV being written, when asked for.
  WavRecorder* wav() { return wav_.get(); }
  /// The instructor's link panel (F2).
  InstructorPanel& instructorPanel() { return instructor_; }
  /// The HUD's own state: the camera on the main view, the frame-time readout.
  HudState& hud() { return hud_; }
  /// The pointer and menu presses of this frame.
  UiInput& uiInput() { return ui_input_; }
  /// The frame size (px).
  int width() const { return options_.width; }
  int height() const { return options_.height; }
  /// Wall-clock figures of the frames drawn.
  RunTimings& timings() { return timings_; }
  const RunTimings& timings() const { return timings_; }

 private:
  Screens(const AppOptions& options, const Scenario& scenario, std::string driver)
      : options_(options), scenario_(scenario), driver_(std::move(driver)) {}
  void take(Display display);
  bool launcher_ = false;   ///< the window is a launcher's
  std::string back_label_;  ///< its menus' way back to it

  AppOptions options_;
  const Scenario& scenario_;
  std::string driver_;
  std::optional<InputConfig> bindings_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<UiLayer> ui_;
  std::unique_ptr<TrainingUi> training_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<ControlInput> input_;
  std::unique_ptr<AudioEngine> audio_;
  std::unique_ptr<WavRecorder> wav_;
  InstructorPanel instructor_;
  HudState hud_;
  UiInput ui_input_;
  double operator_ground_ = 0.0;
  std::optional<WeatherChange>
      weather_shown_;  ///< the instructor's weather shown; none: the scenario's
  double audio_time_ = 0.0;
  std::chrono::steady_clock::time_point last_frame_clock_;
  RunTimings timings_;
};

}  // namespace rcvsim
