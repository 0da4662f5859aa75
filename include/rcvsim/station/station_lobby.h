// The classroom's lobby: one page listing every station with its trainee, exercise, state and
// score, each opening its own station page. The lobby asks each station for its state once a
// second (so a browser needs no token of a station, nor its address to be reachable from it)
// and serves what it last heard.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rcvsim/core/result.h"

namespace rcvsim {

/// A station the lobby lists.
struct LobbyStation {
  std::string host;   ///< its address
  int port = 8740;    ///< its port
  std::string token;  ///< its token when it listens beyond loopback; empty: none
};

/// Parses the --stations list: "HOST:PORT" or "TOKEN@HOST:PORT", separated by commas.
Result<std::vector<LobbyStation>> parseLobbyStations(const std::string& list);

/// How a lobby serves.
struct LobbySettings {
  std::string host = "127.0.0.1";      ///< address to listen on
  int port = 8750;                     ///< port; 0 takes a free one (tests)
  std::vector<LobbyStation> stations;  ///< the stations it lists, in this order
  std::string page_dir;                ///< the folder with lobby.html (assets/station)
  double poll_s = 1.0;                 ///< how often each station is asked for its state
};

/// A running lobby: a poller and a server. Stops when destroyed.
class StationLobby {
 public:
  /// Reads its page and starts listening; fails naming the address or the file.
  static Result<std::unique_ptr<StationLobby>> start(const LobbySettings& settings);
  ~StationLobby();
  StationLobby(const StationLobby&) = delete;
  StationLobby& operator=(const StationLobby&) = delete;

  /// The address to open ("http://127.0.0.1:8750/").
  std::string url() const;
  /// The port it listens on.
  int port() const;
  /// What GET /api/stations answers now: a JSON array, a row per station.
  std::string stationsJson() const;

 private:
  struct Impl;
  explicit StationLobby(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
