// The after-action review of a recorded attempt: the recording is replayed once and its
// snapshots kept, so seeking anywhere in a long run is immediate; the window then plays, scrubs
// and steps through them with the HUD as the trainee saw it, or writes them as frames headless.
// A review session (--review FILE.rec) is one of these; a training session opens one from its
// end screen over the same screens.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "attempt.h"
#include "rcvsim/hud/review_ui.h"
#include "screens.h"
#include "session.h"

namespace rcvsim {

/// A recorded run laid out for the review: the snapshots every `dt` seconds, the camera the
/// trainee had on each, the events, and where the reviewer stands in it.
struct ReviewTrack {
  double dt = 0.05;                 ///< time between snapshots (s)
  std::vector<SimSnapshot> frames;  ///< the run, every dt
  std::vector<int> views;           ///< the trainee's main view at each frame
  std::vector<ReviewMark> marks;    ///< the run's events
  /// the instructor's weather changes and when (s), in order
  std::vector<std::pair<double, WeatherChange>> weather;
  Assessment assessment;     ///< the whole run's metrics, for the figures at the cursor
  double cursor = 0.0;       ///< the reviewer's time (s)
  bool playing = false;      ///< whether time runs
  size_t speed = 2;          ///< index into reviewSpeeds()
  int view = -1;             ///< the reviewer's camera; -1: the trainee's
  bool free_camera = false;  ///< the orbiting camera on the main view
  double orbit_yaw = 3.6, orbit_pitch = 0.5, orbit_distance = 14.0;  ///< the free camera
};

/// How the review keeps its snapshots.
struct ReviewSettings {
  /// time between snapshots (s): fine for a short run, coarser for a long one
  double fine_dt = 0.05, coarse_dt = 0.1, coarse_after_s = 600.0;
  /// the snapshots together stay within this; past it they are spaced further apart (bytes)
  size_t memory_budget = size_t(768) << 20;
};

/// The review of one recording over a session's screens.
class Review {
 public:
  /// Replays `recording` of `scenario` once (a progress bar in a window), keeping a snapshot
  /// every `frame_dt` when given (frames headless), else as `settings` space them.
  static Result<std::unique_ptr<Review>> create(Screens& screens, const Scenario& scenario,
                                                const Recording& recording, std::string title,
                                                std::optional<double> frame_dt,
                                                const ReviewSettings& settings = {});
  /// Shows the instructor's notes on the attempt with its timeline.
  void setNotes(std::string notes) { notes_ = std::move(notes); }
  /// One window frame: the reviewer's keys and pointer, the cursor, the frame drawn. False once
  /// the reviewer leaves (Escape, Q, or the window closed: see windowClosed()).
  bool frame();
  /// Whether the reviewer closed the window, rather than only leaving the review.
  bool windowClosed() const { return window_closed_; }
  /// Writes every snapshot as a PNG into `dir` (the HUD as the trainee saw it), and a video
  /// where ffmpeg is.
  Status writeFrames(const std::string& dir);
  /// The track.
  const ReviewTrack& track() const { return track_; }
  /// The replayed attempt.
  const Attempt& attempt() const { return *attempt_; }

 private:
  Review(Screens& screens, std::string title) : screens_(screens), title_(std::move(title)) {}
  void build(std::optional<double> frame_dt, const ReviewSettings& settings, double duration);
  void apply(const ReviewCommand& command);
  void pollEvents(double wall_dt);
  void present(bool with_controls);

  Screens& screens_;
  std::string title_;
  std::string notes_;
  Recording recording_;
  AttemptPlan plan_;
  std::unique_ptr<Attempt> attempt_;
  ReviewTrack track_;
  std::chrono::steady_clock::time_point last_frame_;
  bool leave_ = false;
  bool window_closed_ = false;
};

/// A session that reviews a recording (--review FILE.rec): in a window, or headless into
/// frames.
class ReviewSession : public Session {
 public:
  /// Loads the recording and its scenario, opens the screens and builds the review.
  static Result<std::unique_ptr<ReviewSession>> create(const AppOptions& options,
                                                       const AppPaths& paths);
  void run() override;
  int finish(const AppPaths& paths) override;
  /// One window frame (see Review::frame).
  bool frame() { return review_->frame(); }
  /// The review.
  const Review& review() const { return *review_; }
  /// The screens.
  Screens& screens() { return *screens_; }

 private:
  ReviewSession(const AppOptions& options, Recording recording, Scenario scenario)
      : options_(options), recording_(std::move(recording)), scenario_(std::move(scenario)) {}

  AppOptions options_;
  Recording recording_;
  Scenario scenario_;
  std::unique_ptr<Screens> screens_;
  std::unique_ptr<Review> review_;
};

}  // namespace rcvsim
