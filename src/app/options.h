// Command-line options of `rcvsim`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/result.h"

namespace rcvsim {

/// What the user asked the app to do.
struct AppOptions {
  bool headless = false;                       ///< render through EGL with no display at all
  bool no_render = false;                      ///< physics only: no GL context, no frames
  int width = 1280;                            ///< HUD frame width (px)
  int height = 720;                            ///< HUD frame height (px)
  double fps = 30.0;                           ///< headless frames per simulated second
  double seconds = 10.0;                       ///< simulated time to run
  std::string autopilot;                       ///< flipflop, none, script:FILE; empty: operator
  std::optional<std::string> screenshot_path;  ///< PNG of the final HUD frame
  std::optional<std::string> json_path;        ///< write the summary as JSON here
  std::optional<std::string> record_path;      ///< write the control stream here
  std::optional<std::string> replay_path;      ///< replay this recording instead of driving
  std::string vehicle_path;                    ///< vehicle file; empty: the scenario's
  std::string scenario_path;                   ///< scenario file; empty: the training yard
  std::vector<std::string> check_paths;        ///< only validate these scenario files
  std::optional<std::string> audio_wav_path;   ///< write what the listener heard (headless)
  double volume = 1.0;                         ///< master volume 0..1
  bool mute = false;                           ///< start muted
  uint64_t seed = 1;                           ///< run seed (with seed_given)
  bool seed_given = false;                     ///< --seed overrides the scenario's seed
  double step_hz = 240.0;                      ///< fixed physics rate
  bool quiet = false;                          ///< print only the summary
  bool help = false;                           ///< print usage and stop
};

/// Parses argv; every bad flag or value is reported.
Result<AppOptions> parseAppOptions(const std::vector<std::string>& args);
/// The usage text.
const char* appUsage();

}  // namespace rcvsim
