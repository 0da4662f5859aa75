// The instructor's station: a page and a small API served over HTTP while a run goes on, for a
// browser on this machine or another. The run publishes what it has (the state as JSON, the
// feeds as pictures) and takes the commands clients sent when it is ready; it never waits on a
// client. Clients are bounded in number, each request in size and time, and a slow client loses
// updates, never the run's. Knows nothing of the simulation: see docs/station-api.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rcvsim/core/instructor.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

/// How a station serves.
struct StationSettings {
  std::string host = "127.0.0.1";   ///< address to listen on; any other than loopback needs a token
  int port = 8740;                  ///< port; 0 takes a free one (tests)
  int max_clients = 8;              ///< requests served at once (live streams included); more: 503
  std::string page_dir;             ///< the folder with the page's own files (assets/station)
  double request_timeout_s = 2.0;   ///< a client that sends or reads nothing this long is dropped
  size_t max_queued_commands = 64;  ///< commands waiting for the run; more: 503
  std::vector<std::string> cameras;  ///< the vehicle's cameras, in mount order (faults name them)
};

/// A picture of one feed: RGBA rows, the top one first.
struct StationPicture {
  int width = 0;              ///< pixels per row
  int height = 0;             ///< rows
  std::vector<uint8_t> rgba;  ///< width * height * 4 bytes
};

/// What a station's clients did so far (for the terminal, tests and the bench).
struct StationCounts {
  uint64_t requests = 0;  ///< requests answered
  uint64_t refused = 0;   ///< answered 401, 4xx or 503
  uint64_t commands = 0;  ///< commands accepted
  int streams = 0;        ///< live streams open now
};

/// Whether `host` is a loopback address (127.0.0.0/8, ::1, localhost).
bool isLoopback(const std::string& host);
/// Splits "HOST:PORT" (IPv6 in brackets: "[::1]:8740"); the error names `flag`.
Result<std::pair<std::string, int>> parseHostPort(const std::string& text, const std::string& flag);

/// A running station server. Publishing and taking commands are cheap and never block on a
/// client: the run's thread only swaps in values under a short lock.
class StationServer {
 public:
  /// Reads the page's files and starts listening; fails naming the address or the file.
  static Result<std::unique_ptr<StationServer>> start(const StationSettings& settings);
  ~StationServer();
  StationServer(const StationServer&) = delete;
  StationServer& operator=(const StationServer&) = delete;

  /// The address clients open ("http://127.0.0.1:8740/"; listening on every address, this
  /// machine's first address beyond loopback).
  std::string url() const;
  /// The port it listens on (the one taken when port 0 was asked for).
  int port() const;
  /// The token every request needs when the station listens beyond loopback ("" when none).
  const std::string& token() const;
  /// Replaces the state clients read (GET /api/state and the live stream): a JSON object.
  void publishState(std::string json);
  /// Replaces what stands still for the run: the map's area, zones, props and obstacles.
  void publishMap(std::string json);
  /// Replaces a feed's picture (main, or a camera's name); encoded once, when a client asks.
  void publishPicture(const std::string& feed, StationPicture picture);
  /// Whether a client asked for a feed in the last two seconds: the run reads its pictures
  /// back only while somebody watches.
  bool feedsWatched() const;
  /// The commands clients sent since the last call, in the order they came.
  std::vector<InstructorCommand> takeCommands();
  /// What its clients did so far.
  StationCounts counts() const;

 private:
  struct Impl;
  explicit StationServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// A command as a client writes it (`{"command": "fault", "kind": "dropout", "duration_s": 2}`);
/// the error names the field that is wrong. `cameras` are the vehicle's, in mount order.
Result<InstructorCommand> parseStationCommand(const std::string& json,
                                              const std::vector<std::string>& cameras);

}  // namespace rcvsim
