#include "session.h"

#include <cstdlib>
#include <filesystem>

#include "editor_session.h"
#include "launcher_session.h"
#include "review.h"
#include "run_inputs.h"
#include "training_session.h"

namespace rcvsim {

namespace {

bool hasEnv(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && value[0] != '\0';
}

}  // namespace

Result<Scenario> replayScenario(const Recording& replay, const std::string& replay_path,
                                const AppPaths& paths) {
  // the scenario's own files inside the recording's folder or the assets, as it names them
  Result<std::string> folder = recordingScenarioFolder(replay, replay_path, paths.assets);
  if (!folder) return folder.errors();
  Result<Scenario> scenario = parseScenario(
      replay.scenario_text, replay_path + "#" + replay.scenario_name, folder.value(), paths.assets);
  if (!scenario) return scenario.errors();
  Result<TrackedVehicleSettings> vehicle =
      parseVehicleSettings(replay.vehicle_text, replay_path + "#vehicle");
  if (!vehicle) return vehicle.errors();
  scenario->sim.vehicle = vehicle.value();
  scenario->sim.seed = replay.seed;
  scenario->sim.step_hz = replay.step_hz;
  if (Status checked = checkRunScenario(scenario.value()); !checked) return checked.errors();
  return scenario;
}

// SDL falls back to an offscreen driver where there is no display: the window would open where
// nobody sees it and its briefing would wait for ever
std::string noDisplayReason() {
  if (hasEnv("DISPLAY") || hasEnv("WAYLAND_DISPLAY") || hasEnv("SDL_VIDEODRIVER")) return "";
  return "there is no display to open a window on (neither DISPLAY nor WAYLAND_DISPLAY is set): "
         "run with --headless, or under xvfb-run";
}

Result<std::optional<InputConfig>> windowBindings(const AppOptions& options, const AppPaths& paths,
                                                  bool windowed) {
  if (!windowed) return std::optional<InputConfig>();
  Result<InputConfig> loaded =
      loadInputConfig(options.bindings_path.value_or(paths.assets + "/input/bindings.toml"));
  if (!loaded) return loaded.errors();
  if (const std::string why = noDisplayReason(); !why.empty())
    return Error{"", 0, 0, "window", why};
  return std::optional<InputConfig>(std::move(loaded).value());
}

Result<std::unique_ptr<Session>> Session::create(const AppOptions& options, const AppPaths& paths) {
  if (options.review) {
    Result<std::unique_ptr<ReviewSession>> review = ReviewSession::create(options, paths);
    if (!review) return review.errors();
    return std::unique_ptr<Session>(std::move(review).value());
  }
  if (options.edit_path) {
    Result<std::unique_ptr<EditorSession>> editor = EditorSession::create(options, paths);
    if (!editor) return editor.errors();
    return std::unique_ptr<Session>(std::move(editor).value());
  }
  // a window without a scenario opens on the launcher
  const bool windowed = !options.headless && !options.no_render;
  if (windowed && options.scenario_path.empty() && !options.replay_path) {
    Result<std::unique_ptr<LauncherSession>> launcher = LauncherSession::create(options, paths);
    if (!launcher) return launcher.errors();
    return std::unique_ptr<Session>(std::move(launcher).value());
  }
  Result<std::unique_ptr<TrainingSession>> training = TrainingSession::create(options, paths);
  if (!training) return training.errors();
  return std::unique_ptr<Session>(std::move(training).value());
}

}  // namespace rcvsim
