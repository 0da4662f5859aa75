// The launcher session: a window opened without --scenario. The trainee signs in, takes the
// course's exercises one after another (the end screen offers the next one a pass opens) or
// practises freely; every attempt goes to the records under their name. The window stays open
// from one exercise to the next: each exercise's training session borrows it and gives it back.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor_session.h"
#include "launcher_settings.h"
#include "rcvsim/hud/launcher_ui.h"
#include "screens.h"
#include "session.h"
#include "training_records.h"
#include "training_session.h"

namespace rcvsim {

class LauncherSession : public Session {
 public:
  /// Opens the records, reads the courses (the shipped ones, or --course) and the scenarios
  /// free practice offers, and opens the window; --trainee signs that trainee in.
  static Result<std::unique_ptr<LauncherSession>> create(const AppOptions& options,
                                                         const AppPaths& paths);
  ~LauncherSession() override;

  void run() override;
  int finish(const AppPaths& paths) override;
  /// One frame: the exercise's while one runs, else the launcher's (events, the screen, what
  /// was chosen). False once the trainee quit.
  bool frame();
  /// The exercise running now in the launcher's window; none on the launcher's screens.
  TrainingSession* exercise() { return exercise_.get(); }

  /// The editor open in the launcher's window; none on the launcher's screens.
  EditorSession* editor() { return editor_.get(); }
  /// The launcher's screens.
  const LauncherUi& ui() const { return ui_; }
  /// What it shows now.
  LauncherView view() const;
  /// The attempts it sent to the records so far.
  int attempts() const { return attempts_; }

 private:
  LauncherSession(const AppOptions& options, const AppPaths& paths)
      : options_(options), paths_(paths) {}
  void pollEvents(UiInput& input);
  void apply(const LauncherAction& action);
  void signIn(const std::string& name);
  void startExercise(const Course* course, const Exercise* exercise, const std::string& scenario);
  void endExercise();
  void startEditor(const std::string& scenario);
  void endEditor();
  std::vector<AttemptRecord> attemptsOf(const std::string& trainee) const;
  void readRecords();

  AppOptions options_;
  AppPaths paths_;
  std::shared_ptr<RecordStore> records_;
  std::vector<std::shared_ptr<const Course>> courses_;
  std::vector<LauncherScenario> scenarios_;
  std::vector<std::string> scenario_files_;
  std::vector<std::string> roster_;            ///< the trainees, as last read
  std::vector<LauncherCourse> courses_shown_;  ///< the trainee's courses, as last read
  LauncherSettings settings_;
  std::string bindings_file_;
  std::optional<InputConfig> bindings_;
  Display display_;
  std::unique_ptr<TrainingSession> exercise_;  ///< running in the window, when one is
  std::unique_ptr<EditorSession> editor_;      ///< the editor in the window, when it is open
  const Course* exercise_course_ = nullptr;    ///< its course, for the next exercise
  LauncherUi ui_;
  std::string trainee_;
  std::string typed_;
  std::string message_;
  UiInput pointer_;
  int attempts_ = 0;
  bool quit_ = false;
};

}  // namespace rcvsim
