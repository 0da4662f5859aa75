// The after-action review's controls over the replayed HUD: a time bar with the run's events
// marked, play and pause, speed, steps, jumps between events, the camera, and the metrics at the
// cursor. Dear ImGui, like the training layer: it fills draw lists the render module draws.
#pragma once

#include <string>
#include <vector>

#include "rcvsim/hud/hud.h"
#include "rcvsim/hud/training_ui.h"

namespace rcvsim {

/// One event on the review's time bar.
struct ReviewMark {
  double time = 0.0;  ///< when (s)
  std::string text;   ///< what happened
  bool bad = false;   ///< an impact, a failure, a reset: drawn in the warning colour
};

/// The figures of the run at the cursor.
struct ReviewReadout {
  double speed_mps = 0.0, throttle = 0.0, steering = 0.0, roll_deg = 0.0, pitch_deg = 0.0;
  int impacts = 0;          ///< collisions up to the cursor
  double distance_m = 0.0;  ///< driven up to the cursor
};

/// Where the review stands, for its controls.
struct ReviewState {
  double time = 0.0;              ///< the cursor (s)
  double duration = 0.0;          ///< the run's length (s)
  double speed = 1.0;             ///< playback speed (x real time)
  bool playing = false;           ///< whether time runs
  std::string view;               ///< the camera on the main view, or "free camera"
  std::vector<ReviewMark> marks;  ///< the run's events, in time order
  ReviewReadout readout;          ///< the figures at the cursor
  std::string title;              ///< the scenario's name and the recording's file
  std::string notes;              ///< the instructor's notes on the attempt; empty: none
};

/// What the reviewer asked for this frame.
struct ReviewCommand {
  /// what to do
  enum class Kind {
    None,
    Seek,
    TogglePlay,
    Slower,
    Faster,
    StepBack,
    StepForward,
    PreviousEvent,
    NextEvent,
    NextView,
    FreeCamera,
    Quit
  };
  Kind kind = Kind::None;  ///< the command
  double time = 0.0;       ///< Seek: where to (s)
};

/// The playback speeds the review steps through, slowest first.
const std::vector<double>& reviewSpeeds();
/// The mark after (`forward`) or before the cursor, or the cursor itself when there is none.
double neighbourMark(const std::vector<ReviewMark>& marks, double time, bool forward);

/// Draws the review's controls on a frame laid out as `layout`; returns the command the pointer
/// gave (keys are the caller's).
ReviewCommand drawReviewControls(const ReviewState& state, const HudLayout& layout);

}  // namespace rcvsim
