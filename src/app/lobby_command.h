// `rcvsim station-lobby --stations HOST:PORT,... [--listen HOST:PORT]`: serves the classroom's
// page of stations until interrupted (Ctrl+C).
#pragma once

#include <string>
#include <vector>

#include "app_paths.h"

namespace rcvsim {

/// Runs the lobby command with its arguments (after "station-lobby"); returns the exit status.
int stationLobbyCommand(const std::vector<std::string>& args, const AppPaths& paths);

}  // namespace rcvsim
