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
  bool headless = false;                   ///< no window (the only mode until the renderer lands)
  double seconds = 10.0;                   ///< simulated time to run
  std::string autopilot = "flipflop";      ///< "flipflop", "none" or "script:FILE"
  std::optional<std::string> json_path;    ///< write the summary as JSON here
  std::optional<std::string> record_path;  ///< write the control stream here
  std::optional<std::string> replay_path;  ///< replay this recording instead of driving
  std::string vehicle_path;                ///< vehicle file; empty: the shipped default
  uint64_t seed = 1;                       ///< run seed
  double step_hz = 240.0;                  ///< fixed physics rate
  bool quiet = false;                      ///< print only the summary
  bool help = false;                       ///< print usage and stop
};

/// Parses argv; every bad flag or value is reported.
Result<AppOptions> parseAppOptions(const std::vector<std::string>& args);
/// The usage text.
const char* appUsage();

}  // namespace rcvsim
