// Where the simulator finds its assets and scenarios: beside an installed executable
// (<prefix>/bin/rcvsim and <prefix>/share/rcvsim/), or in the source tree it was built from.
#pragma once

#include <string>

namespace rcvsim {

/// The folders a run reads from.
struct AppPaths {
  std::string assets;     ///< models, sounds, vehicle files, bindings
  std::string scenarios;  ///< the shipped scenarios (training_yard.toml is the default)
  std::string courses;    ///< the shipped courses (mv3_operator.toml)
  /// The scenario a run without --scenario loads.
  std::string defaultScenario() const { return scenarios + "/training_yard.toml"; }
};

/// $RCVSIM_ASSETS when set; else share/rcvsim/ beside the running executable when it is
/// installed; else the source tree the build came from.
AppPaths findAppPaths();

}  // namespace rcvsim
