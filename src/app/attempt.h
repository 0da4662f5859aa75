// One attempt at a scenario: its simulation, its driver (the trainee, an autopilot or a
// recording), its assessor and its recorder, stepped one fixed step at a time. A session is a
// sequence of attempts; each one that ends keeps its own report and recording.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rcvsim/core/progress.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/records/records.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/assessment.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {

/// How an attempt that had no result yet was left.
enum class Interruption : uint8_t {
  None,       ///< it ran to its result, or is still running
  Abandoned,  ///< the trainee restarted it mid-run
  Stopped,    ///< the trainee quit, --seconds ran out, or a signal ended it
};

/// How reports name an attempt's end: its result ("success", "time-out"), or "abandoned" or
/// "stopped" for one left before it had a result.
const char* attemptResultName(RunState state, Interruption interruption);

/// What an attempt is made from: the scenario (its simulation def possibly overridden), the
/// driver and the recording header every attempt of a session starts from.
struct AttemptPlan {
  const Scenario* scenario = nullptr;  ///< the scenario, which must outlive the attempt
  std::string autopilot;               ///< flipflop, none, script:FILE; empty: the trainee
  const Recording* replay = nullptr;   ///< a recording to play instead, which must outlive it
  Recording header;                    ///< seed, rate, scenario and vehicle text
  double expert_time_s = 0.0;          ///< the scenario's expert run's length; 0: none
  uint64_t steps = 0;                  ///< the steps it may take at most
};

/// Whose attempt it is in the training records: the trainee, and the course's exercise it is
/// of. No trainee: it goes to no records.
struct AttemptOwner {
  std::string trainee;        ///< who drives
  std::string course;         ///< the course's id; empty for free practice
  std::string course_name;    ///< as the course shows it
  std::string exercise;       ///< the exercise's id in the course
  std::string exercise_name;  ///< as the course shows it
};

/// The driver an autopilot spec names: none when the trainee drives, the recording's when one
/// is replayed.
Result<std::unique_ptr<Autopilot>> makeDriver(const std::string& autopilot,
                                              const Recording* replay);

/// The view a scenario starts on: its `cameras.active` camera, or the HUD's default.
int startView(const Scenario& scenario);

/// One attempt, from its first step to its end.
class Attempt {
 public:
  /// Builds the simulation and the driver; `number` counts the session's attempts from 1.
  static Result<std::unique_ptr<Attempt>> create(const AttemptPlan& plan, int number,
                                                 const BuildProgress& progress = {});

  /// The frame the attempt's driver gives for the next step; none when the trainee drives.
  std::optional<ControlFrame> driverFrame();
  /// One fixed step with `control`, `view` on the main screen and the instructor's link
  /// commands given since the last step (a replay adds the recorded ones); all are recorded.
  void step(const ControlFrame& control, int view, std::vector<InstructorCommand> commands = {});
  /// One step of the attempt's own driver (a recording, an autopilot), the camera on the main
  /// view following its camera buttons as the trainee's HUD did; returns the frame stepped.
  ControlFrame stepDriven(HudState& hud);
  /// The events of the last step.
  std::span<const Event> stepEvents() const { return sim_->events(); }
  /// Every event so far, in order.
  const std::vector<Event>& events() const { return events_; }

  /// How the run stands: the simulation's state, or a failure once a criterion's abort value
  /// was reached.
  RunState result() const;
  /// Whether it has its result, or was stopped or abandoned.
  bool over() const { return result() != RunState::Running || interruption_ != Interruption::None; }
  /// Whether it may take another step (not over, steps left).
  bool canStep() const { return !over() && sim_->stepCount() < plan_.steps; }
  /// Whether it has taken every step it may (--seconds, or the recording's length).
  bool spent() const { return sim_->stepCount() >= plan_.steps; }
  /// Leaves a running attempt (a restart, a quit); one with a result keeps it.
  void interrupt(Interruption how);
  /// How it was left, when it was.
  Interruption interruption() const { return interruption_; }
  /// "success", "abandoned", ...: attemptResultName of its state.
  const char* resultName() const { return attemptResultName(result(), interruption_); }
  /// The criterion that ended the run, if one did.
  const CriterionDef* abortedBy() const { return assessor_->aborted(); }

  /// The assessment so far, against the scenario's expert run when it has one; once the
  /// attempt is over it is worked out once and kept.
  const Assessment& assessment() const;
  /// Its running totals, as the end screen, the reports and `rcvsim score` give them.
  RunTally tally() const { return assessment().tally; }
  /// The recording so far, with the state hash it ends on.
  Recording recording() const;
  /// The simulation.
  const Simulation& simulation() const { return *sim_; }
  /// The scenario it runs.
  const Scenario& scenario() const { return *plan_.scenario; }
  /// The recording it replays, if it does.
  const Recording* replay() const { return plan_.replay; }
  /// Its place in the session, from 1.
  int number() const { return number_; }
  /// Its id in the records, made when it started: unique across stations.
  const std::string& id() const { return id_; }
  /// When it started (UTC, ISO 8601).
  const std::string& startedAt() const { return started_at_; }
  /// Whose it is in the records.
  const AttemptOwner& owner() const { return owner_; }
  /// Makes it `owner`'s.
  void setOwner(AttemptOwner owner) { owner_ = std::move(owner); }
  /// The instructor's notes on it.
  const std::string& notes() const { return notes_; }
  /// Sets the instructor's notes.
  void setNotes(std::string notes) { notes_ = std::move(notes); }
  /// Where its report was written, once it was.
  const std::string& reportFolder() const { return report_folder_; }
  /// Notes where its report was written.
  void setReportFolder(std::string folder) { report_folder_ = std::move(folder); }

 private:
  Attempt(const AttemptPlan& plan, int number) : plan_(plan), number_(number) {}

  AttemptPlan plan_;
  int number_ = 1;
  std::string id_ = newUuid();
  std::string started_at_ = utcNow();
  AttemptOwner owner_;
  std::string notes_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<Autopilot> driver_;
  std::unique_ptr<Assessor> assessor_;
  Recording recording_;
  std::vector<Event> events_;
  Interruption interruption_ = Interruption::None;
  mutable std::optional<Assessment> assessment_;
  mutable uint64_t assessed_at_ = UINT64_MAX;  // the step assessment_ is of
  std::string report_folder_;
};

}  // namespace rcvsim
