// Between a training session and its instructor's station (--station): what the run publishes
// (the state ten times a second, the map once, the feeds' pictures while somebody watches) and
// the commands the station's clients sent, handed to the session at its next frame.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "app_paths.h"
#include "attempt.h"
#include "rcvsim/hud/training_ui.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/station/station_server.h"

namespace rcvsim {

/// What the station shows of the session besides the attempt.
struct StationScene {
  SessionPhase phase = SessionPhase::Briefing;  ///< where the session stands
  std::string trainee;                          ///< who drives; empty: nobody signed in
  std::string exercise;                         ///< the course's exercise, or the scenario's name
  bool takes_commands = true;                   ///< false for a replay or a review
  std::string main_view;                        ///< the view on the trainee's main screen
};

/// When a run publishes to its station: the state ten times a second (the issue asks for five
/// at least, and a map's vehicle moving in tenths reads as motion), the feeds' pictures five
/// times a second while somebody watches (each is a read-back of the frame, which the run pays).
class PublishCadence {
 public:
  using Clock = std::chrono::steady_clock;
  /// Whether the state is due at `now` (then it is taken as sent).
  bool stateDue(Clock::time_point now);
  /// Whether the pictures are due at `now`, given whether a client watches the feeds.
  bool picturesDue(Clock::time_point now, bool watched);

 private:
  Clock::time_point last_state_{};
  Clock::time_point last_pictures_{};
};

/// Publishes the HUD as the trainee sees it ("main"), each of the first `cameras` views' windows
/// as they arrived over the link (by name), and all of them side by side ("cameras").
void publishFeedPictures(StationServer& server, Renderer& renderer, size_t cameras);

/// A session's station: the server and what it was last sent.
class StationBridge {
 public:
  /// Serves the station at `address` ("HOST:PORT") for runs of `scenario`, with the map of
  /// `simulation` (one of its runs); prints where.
  static Result<std::unique_ptr<StationBridge>> start(const std::string& address, int max_clients,
                                                      const AppPaths& paths,
                                                      const Scenario& scenario,
                                                      const Simulation& simulation);
  /// Publishes the attempt's state when a tenth of a second has passed since the last time
  /// (always when `now_anyway`), and the feeds' pictures five times a second while watched.
  void publish(const Attempt& attempt, const StationScene& scene, Renderer* renderer,
               bool now_anyway = false);
  /// The commands clients sent since the last call.
  std::vector<InstructorCommand> takeCommands() { return server_->takeCommands(); }
  /// The token the station needs beyond loopback ("" on loopback).
  const std::string& token() const { return server_->token(); }
  /// The server (for tests and the bench).
  StationServer& server() { return *server_; }
  /// A new attempt: its path starts again.
  void newAttempt() { path_.clear(); }

 private:
  using Clock = std::chrono::steady_clock;
  StationBridge(std::unique_ptr<StationServer> server, const Scenario& scenario)
      : server_(std::move(server)), scenario_(scenario) {}
  std::unique_ptr<StationServer> server_;
  const Scenario& scenario_;
  std::vector<std::pair<double, double>> path_;  ///< the vehicle's ground track so far
  PublishCadence cadence_;
};

}  // namespace rcvsim
