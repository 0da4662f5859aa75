// The launcher's settings, kept between runs in $XDG_CONFIG_HOME/rcvsim/settings.toml
// (~/.config/rcvsim/settings.toml): the volume, the sound at the start, the window's size and
// the views' quality.
#pragma once

#include <string>

#include "rcvsim/core/result.h"
#include "rcvsim/hud/launcher_ui.h"

namespace rcvsim {

/// Where the settings are kept.
std::string settingsPath();
/// The settings in `path`; the defaults when there is no file. A bad file is an error naming
/// its line and key (the launcher says so and goes on with the defaults).
Result<LauncherSettings> loadSettings(const std::string& path);
/// Keeps `settings` in `path`, whole or not at all.
Status saveSettings(const std::string& path, const LauncherSettings& settings);

}  // namespace rcvsim
