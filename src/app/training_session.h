// A training session: attempts at one scenario, one after another, presented on the screens
// and stepped by a fixed-step clock in a window, or as fast as they go headless. Every attempt
// that ends (a result, a restart mid-run, a quit) keeps its own report folder and recording.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "attempt.h"
#include "review.h"
#include "screens.h"
#include "session.h"
#include "station_bridge.h"
#include "step_clock.h"
#include "text_entry.h"
#include "training_records.h"

namespace rcvsim {

/// An attempt of the session that ended, as the session remembers it.
struct EndedAttempt {
  int number = 0;             ///< from 1
  std::string result;         ///< "success", "abandoned", ...
  double score = 0.0;         ///< its total score
  std::string report_folder;  ///< where its report went; empty when none was written
};

class TrainingSession : public Session {
 public:
  /// Loads the scenario (or the recording's), opens a window or a headless context, builds the
  /// first attempt (showing its progress when that takes long), the views, input and sound.
  /// With --trainee every attempt that ends goes to the records; with --course the scenario is
  /// the trainee's exercise. A launcher hands over its trainee context and its window.
  static Result<std::unique_ptr<TrainingSession>> create(const AppOptions& options,
                                                         const AppPaths& paths);
  static Result<std::unique_ptr<TrainingSession>> create(const AppOptions& options,
                                                         const AppPaths& paths,
                                                         TraineeContext trainee,
                                                         Display* display = nullptr);
  ~TrainingSession() override;

  void run() override;
  int finish(const AppPaths& paths) override;
  /// One pass of the window loop: events, the steps the wall clock asks for, a frame, the
  /// trainee's choice (or, reviewing an attempt, the reviewer's). False once the session is
  /// over.
  bool frame();

  /// Where the session stands.
  SessionPhase phase() const { return phase_; }
  /// The current attempt.
  const Attempt& attempt() const { return *attempt_; }
  /// Its simulation.
  const Simulation& simulation() const { return attempt_->simulation(); }
  /// The scenario the session runs.
  const Scenario& scenario() const { return scenario_; }
  /// The current attempt's events, in order.
  const std::vector<Event>& events() const { return attempt_->events(); }
  /// The current attempt's recording.
  Recording recording() const { return attempt_->recording(); }
  /// Restarts the trainee asked for.
  int restarts() const { return restarts_; }
  /// The attempts that went to the records so far.
  int recordedAttempts() const { return recorded_; }
  /// The attempts that ended so far, in order.
  const std::vector<EndedAttempt>& endedAttempts() const { return ended_; }
  /// What the instructor's panel or station gives, applied with the next step and kept in the
  /// recording.
  void giveCommand(const InstructorCommand& command) { instructor_commands_.push_back(command); }
  /// The review of the last attempt, while the trainee watches it from the end screen.
  const Review* review() const { return review_.get(); }
  /// The exercise the last attempt's pass opened, which its end screen offers; none else.
  const Exercise* offeredNextExercise() const { return next_exercise_; }
  /// The exercise the trainee chose to go on to from the end screen; none when they did not.
  const Exercise* chosenNextExercise() const { return next_chosen_ ? next_exercise_ : nullptr; }
  /// Whether the window was closed (not left for the launcher from a menu).
  bool windowClosed() const { return window_closed_; }
  /// Who trains, and on what; no trainee: nothing is recorded.
  const TraineeContext& trainee() const { return trainee_; }
  /// The screens.
  Screens& screens() { return *screens_; }
  /// The renderer, when the session draws.
  Renderer* renderer() { return screens_->renderer(); }
  /// The instructor's station, when --station serves one.
  StationBridge* station() { return station_.get(); }

 private:
  TrainingSession(const AppOptions& options, Scenario scenario)
      : options_(options), scenario_(std::move(scenario)) {}
  Status prepare(const AppPaths& paths, Display* display);
  void recordAttempt();
  void saveNotes();
  Result<std::unique_ptr<Attempt>> buildAttempt(int number);
  void restart();
  void endAttempt(Interruption how);
  void enterPhase(SessionPhase phase);
  void pollEvents();
  void driveByClock();
  ControlFrame nextControl();
  void stepOnce(const ControlFrame& control);
  UiChoice present(bool draw);
  void apply(UiChoice choice);
  void runHeadless();
  void runHeadlessInRealTime();
  void stepNow();
  void serveStation(bool now_anyway = false);
  void takeStationCommand(InstructorCommand command);
  void startReview();
  std::string nextReportFolder() const;
  bool windowRun() const { return windowed_ && !replay_; }

  AppOptions options_;
  AppPaths paths_;
  Scenario scenario_;
  std::optional<Recording> replay_;
  TraineeContext trainee_;
  AttemptPlan plan_;
  bool windowed_ = false;
  std::unique_ptr<Screens> screens_;
  std::unique_ptr<Attempt> attempt_;
  std::vector<EndedAttempt> ended_;
  std::unique_ptr<Review> review_;
  std::optional<StepClock> clock_;
  std::unique_ptr<StationBridge> station_;

  SessionPhase phase_ = SessionPhase::Loading;
  uint32_t pending_buttons_ = 0;              ///< chosen in a menu, applied with the next step
  std::optional<ControlFrame> held_control_;  ///< the frame a pause press came with
  std::vector<InstructorCommand> instructor_commands_;  ///< given, for the next step
  std::vector<Event> frame_events_;  ///< events of the steps since the last frame
  uint32_t frame_buttons_ = 0;       ///< buttons pressed since the last frame
  bool muted_before_pause_ = false;
  bool quit_ = false;
  int restarts_ = 0;
  int recorded_ = 0;                         ///< attempts stored in the records
  std::string standard_;                     ///< how the last attempt stood against its standard
  bool passed_ = false;                      ///< it met it
  const Exercise* next_exercise_ = nullptr;  ///< what its pass opened, offered on the end screen
  bool next_chosen_ = false;                 ///< the trainee chose it
  bool window_closed_ = false;               ///< the window's close button, or the desktop's quit
  std::string typed_notes_;                  ///< the instructor's notes as being typed
  TextEntryKeys notes_keys_;  ///< Return or Escape typed into them since the last frame
};

}  // namespace rcvsim
