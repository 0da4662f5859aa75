// The training layer over the operator's HUD: the briefing, the panels while driving (objectives,
// time left, the way to the current goal, a map, tow and carry prompts, tilt), the pause menu and
// the end screen. Drawn with Dear ImGui and no graphics API: it fills ImGui's draw lists, which
// the render module draws (rcvsim/render/ui_layer.h), so it needs a current ImGui context.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/event.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/core/tilt.h"
#include "rcvsim/hud/hud.h"

namespace rcvsim {

/// Where a training session stands.
enum class SessionPhase : uint8_t {
  Loading,   ///< the world is being built
  Briefing,  ///< the scenario is presented; nothing moves until the trainee starts
  Driving,   ///< the simulation runs
  Paused,    ///< the simulation stands still; the pause menu is open
  Ended,     ///< the run has a result; the end screen is open
};

/// What the trainee chose on a screen. Quit is given only once the trainee confirmed it;
/// ShowBriefing (the pause menu's) the training layer answers itself.
enum class UiChoice : uint8_t {
  None,
  Start,
  Resume,
  Restart,
  ResetVehicle,
  ShowBriefing,
  Review,
  NextExercise,
  OpenNotes,
  SaveNotes,
  Quit
};

/// The fonts the UI layer loads, in this order.
enum class UiFont : uint8_t { Body, Heading, Banner };
/// Number of UiFont values.
inline constexpr int kUiFontCount = 3;

/// The UI's input for one frame: the pointer, and menu keys or buttons that went down.
struct UiInput {
  float pointer_x = -1.0f;          ///< pointer position in the HUD frame (px); negative: none
  float pointer_y = -1.0f;          ///< pointer position, from the top (px)
  bool pointer_down = false;        ///< left button held
  bool pressed_this_frame = false;  ///< the left button went down since the last UI frame
  bool release_pending = false;     ///< and up again: the UI sees the click, then the release
  bool up = false;                  ///< menu: previous entry
  bool down = false;                ///< menu: next entry
  bool confirm = false;             ///< menu: choose the entry
  bool back = false;                ///< menu: leave it (resume from pause)
};

/// One row of the controls legend.
struct LegendRow {
  std::string action;    ///< what it does ("Tow rope")
  std::string controls;  ///< what does it ("T", "X button")
};

/// What stays the same through a session, for the screens and panels.
struct SessionInfo {
  std::string name;                     ///< the scenario's name
  std::string description;              ///< its briefing text
  std::vector<LegendRow> controls;      ///< the controls of the device in use
  std::string device;                   ///< "keyboard", "gamepad: ...", "autopilot", "replay"
  std::string start_control = "Enter";  ///< what starts the run from the briefing
  std::string pause_control;            ///< what opens the pause menu; empty: nothing can
  std::string tow_control = "T";        ///< what ties or unties the rope
  std::string carry_control = "E";      ///< what picks up or sets down a load
  std::vector<std::string> prop_names;  ///< by PropId index, for prompts and messages
  double tip_roll_deg = 35.0;           ///< roll at which the vehicle tips over (deg)
  double tip_pitch_deg = 45.0;          ///< pitch at which it tips over (deg)
  bool can_restart = true;              ///< whether the menus offer a restart
  bool can_review = true;               ///< whether the end screen offers a review of the attempt
  std::string quit_label = "Quit";      ///< the menus' last entry ("Back to the exercises")
  bool quit_closes_app = true;          ///< Quit closes rcvsim; false: back to the launcher
  bool can_take_notes = false;          ///< the end screen takes the instructor's notes
  std::string station;  ///< the instructor's station's address and token (the pause screen's)
};

/// What the end screen shows of an attempt beside its objectives.
struct AttemptFigures {
  RunTally tally;               ///< its totals, as every report gives them
  std::optional<double> score;  ///< its total score (0..100), once it is over
  std::string report_folder;    ///< where its report and recording went, once written
  std::string standard;         ///< how it stands against its exercise's standard, if any
  bool passed = false;          ///< it met that standard
  std::string next_exercise;    ///< the course's next exercise it opened; empty: none
  std::string notes;            ///< the instructor's notes kept with it
  std::string typed_notes;      ///< the notes as being typed, while the notes are open
};

/// The end screen's line of totals ("Time 01:02    Distance 12.3 m    Impacts 2    Resets 0").
std::string tallyLine(const RunTally& tally);

/// The way to the current goal.
struct Guidance {
  std::string what;          ///< the goal's description
  double distance_m = 0.0;   ///< from the vehicle to its place (m)
  double bearing_deg = 0.0;  ///< from the vehicle's heading to it, + to the right (deg)
};

/// The speed limit in force and how the vehicle stands against it, as the HUD shows it.
struct SpeedLimitReading {
  double limit_kmh = 0.0;  ///< the limit, to the tenth shown
  double speed_kmh = 0.0;  ///< the vehicle's speed, to the tenth shown
  bool warning = false;    ///< at 90 % of the limit or more: the trainee is told to slow down
  bool broken = false;     ///< the limit was broken: its objective failed
};
/// The tightest speed limit in force now (or the one that was broken); none when none applies.
std::optional<SpeedLimitReading> speedLimitReading(const SimSnapshot& snap);
/// Share of a speed limit from which the HUD warns before the limit is broken.
inline constexpr double kSpeedWarning = 0.9;

/// The first goal open now and the way to its place; none when no goal has one.
std::optional<Guidance> currentGuidance(const SimSnapshot& snap);

/// "09:05" for 545 s; "1:02:03" past an hour; negative times count as 0.
std::string formatClock(double seconds);

/// The prompt for what the tow and carry controls would do now ("E  pick up stretcher"), one
/// line each; empty when there is nothing to do.
std::vector<std::string> holdPrompts(const HoldSnapshot& hold, const SessionInfo& info);
/// What the trainee is told when an event happens; empty for events that need no message.
std::string eventMessage(const Event& e, const SessionInfo& info,
                         const std::vector<ObjectiveSnapshot>& objectives);

/// Keyboard and gamepad selection in a menu of `count` entries.
struct MenuCursor {
  int selected = 0;  ///< the entry a confirm chooses
  /// Moves with up and down (wrapping) and returns the entry chosen this frame, or -1.
  int navigate(const UiInput& input, int count);
};

/// The training layer: screens, panels and the messages of recent events.
class TrainingUi {
 public:
  /// A layer for one session.
  explicit TrainingUi(SessionInfo info);

  /// Turns the events of the last steps into messages shown for a few seconds.
  void takeEvents(const std::vector<Event>& events, const SimSnapshot& snap);
  /// A screen of `phase` opens: on its first entry, with nothing over it.
  void open(SessionPhase phase);
  /// Draws this frame's panels and the screen of `phase`; returns what the trainee chose.
  /// Quit asks once before it is given.
  UiChoice draw(SessionPhase phase, const SimSnapshot& snap, const HudLayout& layout,
                const UiInput& input, const AttemptFigures& figures = {});
  /// Draws the loading screen: `stage` and a bar at `fraction` (0..1) on a `width` x `height`
  /// frame.
  void drawLoading(const std::string& stage, double fraction, int width, int height);
  /// Clears the messages and the menu cursors, for a restarted run.
  void reset();
  /// The session's fixed information.
  const SessionInfo& info() const { return info_; }
  /// Whether the instructor's notes are open: the keyboard types into them.
  bool typingNotes() const { return overlay_ == Overlay::Notes; }
  /// The instructor's station's line for the pause screen ("" when none is served).
  void setStation(std::string line) { info_.station = std::move(line); }
  /// Updates the device shown (a gamepad plugged in or out).
  void setDevice(std::string device, std::vector<LegendRow> controls);

  /// A message and when it was given (simulation time, s).
  struct Message {
    std::string text;      ///< what it says
    double time = 0;       ///< when
    bool bad = false;      ///< a refusal or a failure: drawn in the warning colour
    double seconds = 5.0;  ///< how long it shows (an instructor's message: long enough to read)
  };
  /// The messages shown now.
  const std::vector<Message>& messages() const { return messages_; }

 private:
  /// A menu entry: what it chooses and its label.
  using Entry = std::pair<UiChoice, std::string>;
  /// What the screens show over the phase's own: the briefing again, a quit to confirm.
  enum class Overlay : uint8_t { None, Briefing, ConfirmQuit, Notes };

  UiChoice drawBriefing(const SimSnapshot& snap, const HudLayout& layout, const UiInput& input,
                        bool from_pause);
  UiChoice drawPauseMenu(const HudLayout& layout, const UiInput& input);
  UiChoice drawEndScreen(const SimSnapshot& snap, const HudLayout& layout, const UiInput& input,
                         const AttemptFigures& figures);
  UiChoice drawConfirmQuit(const HudLayout& layout, const UiInput& input);
  UiChoice drawNotes(const HudLayout& layout, const UiInput& input, const AttemptFigures& figures);
  UiChoice drawMenuButtons(const std::vector<Entry>& entries, const UiInput& input);
  void drawDrivingPanels(SessionPhase phase, const SimSnapshot& snap, const HudLayout& layout);
  void openOverlay(Overlay overlay);

  SessionInfo info_;
  std::vector<Message> messages_;
  MenuCursor cursor_;  ///< the open menu's; every menu opens on its first entry
  Overlay overlay_ = Overlay::None;
};

}  // namespace rcvsim
