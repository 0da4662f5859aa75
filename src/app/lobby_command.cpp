#include "lobby_command.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "interrupt.h"
#include "options.h"
#include "rcvsim/station/station_lobby.h"
#include "rcvsim/station/station_server.h"

namespace rcvsim {

namespace {

constexpr const char* kUsage =
    "usage: rcvsim station-lobby --stations HOST:PORT[,HOST:PORT...] [--listen HOST:PORT]\n"
    "  Serves one page (default http://127.0.0.1:8750/) listing every station with its\n"
    "  trainee, exercise, state and score; each row opens its station's page. A station\n"
    "  that listens beyond loopback is named with its token: TOKEN@HOST:PORT.\n";

int usageError(const std::string& message) {
  std::fprintf(stderr, "rcvsim: station-lobby: %s\n%s", message.c_str(), kUsage);
  return kExitBadInput;
}

}  // namespace

int stationLobbyCommand(const std::vector<std::string>& args, const AppPaths& paths) {
  LobbySettings settings;
  settings.page_dir = paths.assets + "/station";
  bool named = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    if (flag == "--help" || flag == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (flag != "--stations" && flag != "--listen") return usageError("unknown flag " + flag);
    if (i + 1 >= args.size()) return usageError(flag + " needs a value");
    const std::string& value = args[++i];
    if (flag == "--stations") {
      Result<std::vector<LobbyStation>> stations = parseLobbyStations(value);
      if (!stations) return usageError(stations.errors().front().describe());
      settings.stations = std::move(stations).value();
      named = true;
    } else {
      Result<std::pair<std::string, int>> where = parseHostPort(value, "--listen");
      if (!where) return usageError(where.errors().front().describe());
      settings.host = where->first;
      settings.port = where->second;
    }
  }
  if (!named) return usageError("--stations names the stations to list");
  Result<std::unique_ptr<StationLobby>> lobby = StationLobby::start(settings);
  if (!lobby) return usageError(lobby.errors().front().describe());
  std::printf("lobby        %s (%zu stations; Ctrl+C stops it)\n", lobby.value()->url().c_str(),
              settings.stations.size());
  std::fflush(stdout);
  installStopSignals();
  while (!stopRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return 0;
}

}  // namespace rcvsim
