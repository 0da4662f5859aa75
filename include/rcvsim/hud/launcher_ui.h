// The launcher: what a window opens on without --scenario. The trainee signs in (picks a name
// from the roster or adds one), follows a course (its exercises with their state: locked,
// open, passed with the best score and attempts, closed) or practises freely on any shipped
// scenario, and sets the sound and window size. It draws Dear ImGui screens from plain values
// and says what was chosen; the app keeps the records and runs the exercises.
#pragma once

#include <string>
#include <vector>

#include "rcvsim/hud/training_ui.h"

namespace rcvsim {

/// An exercise as the launcher lists it.
struct LauncherExercise {
  std::string id;      ///< its id in the course
  std::string name;    ///< as the trainee reads it
  std::string module;  ///< the module it is in
  std::string state;   ///< "locked", "open", "passed" or "closed"
  std::string detail;  ///< "best 94, 2 attempts", "pass yard first", ...
};

/// A course as the launcher lists it for the trainee signed in.
struct LauncherCourse {
  std::string name;                         ///< "MV-3 operator"
  std::string description;                  ///< what it trains
  std::vector<LauncherExercise> exercises;  ///< in the course's order
};

/// A scenario free practice offers.
struct LauncherScenario {
  std::string name;  ///< its name
  std::string file;  ///< its file, for the trainee to tell two apart
};

/// The settings the launcher changes, kept between runs.
struct LauncherSettings {
  double volume = 1.0;           ///< master volume 0..1
  bool mute = false;             ///< start muted
  int width = 1280;              ///< the window's width (px), from the next start
  int height = 720;              ///< its height (px)
  std::string quality = "high";  ///< the views' detail: "low", "medium" or "high"
};

/// What the launcher shows.
struct LauncherView {
  std::vector<std::string> roster;          ///< the trainees, by name
  std::string trainee;                      ///< who is signed in; empty: nobody yet
  std::string records;                      ///< where the records are
  std::vector<LauncherCourse> courses;      ///< the courses, as the trainee stands with them
  std::vector<LauncherScenario> scenarios;  ///< what free practice offers
  LauncherSettings settings;                ///< as they are now
  std::string bindings;                     ///< the input bindings file in use
  std::string typed;                        ///< the name being typed on the add-a-trainee screen
  std::string message;                      ///< a refusal to show (a bad name), or empty
};

/// What the trainee chose on the launcher.
struct LauncherAction {
  enum class Kind : uint8_t {
    None,
    SignIn,         ///< as `name`, from the roster
    AddTrainee,     ///< `name` typed in: added to the roster and signed in
    StartExercise,  ///< exercise `exercise` of course `course` (an index into the courses)
    StartScenario,  ///< free practice on scenario `scenario` (an index)
    EditScenario,   ///< the instructor's editor on scenario `scenario` (an index)
    SignOut,        ///< back to the roster
    SaveSettings,   ///< keep `settings`
    Quit,           ///< close the window
  };
  Kind kind = Kind::None;
  std::string name;           ///< SignIn, AddTrainee
  size_t course = 0;          ///< StartExercise
  std::string exercise;       ///< StartExercise
  size_t scenario = 0;        ///< StartScenario
  LauncherSettings settings;  ///< SaveSettings
};

/// The launcher's screens and where the trainee is in them.
class LauncherUi {
 public:
  /// Which screen is open.
  enum class Screen : uint8_t {
    SignIn,
    AddTrainee,
    Home,
    FreePractice,
    EditScenario,
    Settings,
    ConfirmQuit
  };

  /// Draws the open screen into a `width` x `height` frame (an ImGui frame must be open);
  /// returns what was chosen this frame.
  LauncherAction draw(const LauncherView& view, const UiInput& input, int width, int height);
  /// The open screen.
  Screen screen() const { return screen_; }
  /// Opens `screen` on its first entry.
  void open(Screen screen);
  /// Whether a name is being typed: the keyboard types then, it does not walk the menus.
  bool typing() const { return screen_ == Screen::AddTrainee; }

 private:
  LauncherAction drawSignIn(const LauncherView& view, const UiInput& input);
  LauncherAction drawAddTrainee(const LauncherView& view, const UiInput& input);
  LauncherAction drawHome(const LauncherView& view, const UiInput& input);
  LauncherAction drawFreePractice(const LauncherView& view, const UiInput& input);
  LauncherAction drawEditScenario(const LauncherView& view, const UiInput& input);
  LauncherAction drawSettings(const LauncherView& view, const UiInput& input);
  LauncherAction drawConfirmQuit(const UiInput& input);

  Screen screen_ = Screen::SignIn;
  Screen before_quit_ = Screen::SignIn;
  Screen before_edit_ = Screen::SignIn;  ///< where the scenario list goes back to
  MenuCursor cursor_;
  LauncherSettings editing_;  ///< the settings as the settings screen changes them
};

}  // namespace rcvsim
