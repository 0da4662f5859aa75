// Command-line options of `rcvsim`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/result.h"
#include "rcvsim/render/render_quality.h"

namespace rcvsim {

/// What the user asked the app to do.
struct AppOptions {
  bool headless = false;   ///< render through EGL with no display at all
  bool no_render = false;  ///< physics only: no GL context, no frames
  int width = 1280;        ///< HUD frame width (px)
  int height = 720;        ///< HUD frame height (px)
  double fps = 30.0;       ///< headless frames per simulated second
  /// simulated time to run at most; unset: until the run ends (a window) or 10 s (headless)
  std::optional<double> seconds;
  std::string autopilot;                        ///< flipflop, none, script:FILE; empty: operator
  std::optional<std::string> screenshot_path;   ///< PNG of the final HUD frame
  std::optional<std::string> json_path;         ///< write the summary as JSON here
  std::optional<std::string> junit_path;        ///< write the objectives as a JUnit XML report
  std::optional<std::string> report_dir;        ///< write the instructor's report folder here
  std::optional<std::string> record_path;       ///< write the control stream here
  std::optional<std::string> replay_path;       ///< replay this recording instead of driving
  bool review = false;                          ///< review the replayed run instead of running it
  std::optional<std::string> frames_dir;        ///< a headless review writes its frames here
  std::string vehicle_path;                     ///< vehicle file; empty: the scenario's
  std::string scenario_path;                    ///< scenario file; empty: the training yard
  std::vector<std::string> check_paths;         ///< only validate these files
  std::optional<std::string> edit_path;         ///< open this scenario in the editor
  std::optional<std::string> edit_from;         ///< a new one's template: "yard" or a scenario
  std::optional<std::string> bindings_path;     ///< input bindings instead of the shipped ones
  std::optional<std::string> audio_wav_path;    ///< write what the listener heard (headless)
  double volume = 1.0;                          ///< master volume 0..1
  bool mute = false;                            ///< start muted
  RenderQuality quality = RenderQuality::High;  ///< the views' detail
  std::optional<uint64_t> seed;                 ///< overrides the scenario's seed
  std::optional<double> step_hz;                ///< overrides the scenario's physics rate
  bool quiet = false;                           ///< print only the summary
  bool skip_briefing = false;                   ///< a window run starts driving at once
  std::string trainee;                          ///< who drives: their attempts are recorded
  std::optional<std::string> course_path;       ///< the course the attempts belong to
  std::string exercise;                         ///< the course's exercise; empty: the next open
  std::optional<std::string> records;           ///< a records file or postgresql:// URL
  std::optional<std::string> station;           ///< serve the instructor's station: HOST:PORT
  int station_clients = 8;                      ///< the station's clients at once, at most
  bool help = false;                            ///< print usage and stop
};

/// How a run ends, as its exit status: CI can gate on it.
enum ExitCode : int {
  kExitSuccess = 0,   ///< every objective met (or the replay matched)
  kExitError = 1,     ///< an output could not be written, or a replay diverged
  kExitBadInput = 2,  ///< a bad flag, scenario, vehicle file, script, bindings or recording
  kExitFailure = 3,   ///< an objective failed
  kExitTimeOut = 4,   ///< the scenario's time limit passed first
  kExitStopped = 5,   ///< stopped before its end: the operator quit, or --seconds ran out
  kExitAborted = 6,   ///< the vehicle could not be kept stable (a reset storm)
};

/// Parses argv; every bad flag or value is reported.
Result<AppOptions> parseAppOptions(const std::vector<std::string>& args);
/// The usage text.
const char* appUsage();

}  // namespace rcvsim
