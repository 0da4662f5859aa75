// One training session: the simulation, its driver (the operator or an autopilot), the views, the
// training layer's screens, the sound and the input, wired together and run from briefing to
// result. A restart builds the simulation again; the views and the window stay.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app_paths.h"
#include "options.h"
#include "rcvsim/audio/audio_engine.h"
#include "rcvsim/audio/wav.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/hud/instructor_ui.h"
#include "rcvsim/hud/review_ui.h"
#include "rcvsim/hud/training_ui.h"
#include "rcvsim/input/control_input.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/render/ui_layer.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/assessment.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {

/// Wall-clock figures of a run.
struct RunTimings {
  double wall_s = 0.0;           ///< seconds the run took
  double first_frame_s = 0.0;    ///< from process start to the first frame drawn
  std::vector<double> frame_ms;  ///< every frame's render time, in order
};

/// The scenario a recording carries, with its vehicle, seed and rate; its own files are looked
/// for where it lay when recorded, else beside the recording.
Result<Scenario> replayScenario(const Recording& replay, const std::string& replay_path,
                                const AppPaths& paths);

/// A recorded run laid out for the after-action review: the snapshots every `dt` seconds, the
/// camera the trainee had on each, the events, and where the reviewer stands in it.
struct ReviewTrack {
  double dt = 0.05;                 ///< time between snapshots (s)
  std::vector<SimSnapshot> frames;  ///< the run, every dt
  std::vector<int> views;           ///< the trainee's main view at each frame
  std::vector<ReviewMark> marks;    ///< the run's events
  Assessment assessment;            ///< the whole run's metrics, for the figures at the cursor
  double cursor = 0.0;              ///< the reviewer's time (s)
  bool playing = false;             ///< whether time runs
  size_t speed = 2;                 ///< index into reviewSpeeds()
  int view = -1;                    ///< the reviewer's camera; -1: the trainee's
  bool free_camera = false;         ///< the orbiting camera on the main view
  double orbit_yaw = 3.6, orbit_pitch = 0.5, orbit_distance = 14.0;  ///< the free camera
};

class Session {
 public:
  /// Loads the scenario (or the recording's), opens a window or a headless context, builds the
  /// simulation (showing its progress when that takes long), the views, input and sound.
  static Result<std::unique_ptr<Session>> create(const AppOptions& options, const AppPaths& paths);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Runs the session to its end: in a window until the trainee quits (or --seconds is spent),
  /// headless until the scenario ends or --seconds is spent.
  void run();
  /// One pass of the window loop: events, the steps the wall clock asks for, a frame, the
  /// trainee's choice (or, reviewing, the reviewer's). False once the session is over.
  bool frame();

  /// Where the session stands.
  SessionPhase phase() const { return phase_; }
  /// The simulation of the current attempt.
  const Simulation& simulation() const { return *sim_; }
  /// The scenario it runs.
  const Scenario& scenario() const { return scenario_; }
  /// The recording being replayed, if any.
  const std::optional<Recording>& replay() const { return replay_; }
  /// What a --record run writes for the current attempt: the scenario and vehicle files, the
  /// seed, the rate and the controls.
  Recording recording() const;
  /// How long the run took.
  const RunTimings& timings() const { return timings_; }
  /// Every event of the current attempt, in order.
  const std::vector<Event>& events() const { return events_; }
  /// Restarts the trainee asked for.
  int restarts() const { return restarts_; }
  /// How the run stands: the simulation's state, or a failure once a criterion's abort value
  /// was reached.
  RunState result() const;
  /// The criterion that ended the run, if one did.
  const CriterionDef* abortedBy() const { return assessor_->aborted(); }
  /// The assessment of the current attempt, against the scenario's expert run when it has one.
  Assessment assessment() const;
  /// The review, when the session reviews a recording (--review).
  const ReviewTrack* review() const { return review_.get(); }
  /// What the instructor's panel gives: a change to the link or a fault, applied with the next
  /// step and kept in the recording.
  void giveLinkCommand(const LinkCommand& command) { instructor_commands_.push_back(command); }
  /// The renderer, when the run draws.
  Renderer* renderer() { return renderer_.get(); }
  /// The WAV being written, when asked for.
  WavRecorder* wav() { return wav_.get(); }

 private:
  using Clock = std::chrono::steady_clock;

  Session(const AppOptions& options, Scenario scenario);
  Status prepare(const AppPaths& paths);
  Status openContext(const AppPaths& paths);
  Status openViews(const AppPaths& paths);
  Status openSound(const AppPaths& paths);
  SessionInfo sessionInfo() const;
  Result<std::unique_ptr<Simulation>> buildSimulation();
  void drawLoading(const std::string& stage, double fraction);
  void startRun();
  void restart();
  void pollEvents();
  void driveByClock();
  ControlFrame nextControl();
  void stepOnce(const ControlFrame& control);
  UiChoice present(bool draw);
  void apply(UiChoice choice);
  void enterPhase(SessionPhase phase);
  void runHeadless();
  void buildReviewTrack();
  bool reviewFrame();
  void pollReviewEvents(double wall_dt);
  void applyReview(const ReviewCommand& command);
  void presentReview(bool with_controls);
  void writeReviewFrames();

  AppOptions options_;
  Scenario scenario_;
  std::optional<Recording> replay_;
  Recording recording_header_;  ///< what every attempt's recording starts from
  Recording recording_;
  SimulationDef def_;
  std::string autopilot_;  ///< the autopilot's spec; empty: the operator drives
  uint64_t steps_ = 0;
  bool windowed_ = false;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<Autopilot> driver_;
  std::unique_ptr<Assessor> assessor_;
  std::unique_ptr<ReviewTrack> review_;
  double expert_time_s_ = 0.0;  ///< the expert run's length; 0: the scenario has none
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<UiLayer> ui_;
  std::unique_ptr<TrainingUi> training_;
  std::unique_ptr<Renderer> renderer_;
  std::optional<InputConfig> bindings_;  ///< read for every window
  std::unique_ptr<ControlInput> input_;
  std::unique_ptr<AudioEngine> audio_;
  std::unique_ptr<WavRecorder> wav_;
  double operator_ground_ = 0.0;

  SessionPhase phase_ = SessionPhase::Loading;
  HudState hud_;
  UiInput ui_input_;                              ///< pointer and menu edges of this frame
  uint32_t pending_buttons_ = 0;                  ///< chosen in a menu, applied with the next step
  std::optional<ControlFrame> held_control_;      ///< the frame a pause press came with
  InstructorPanel instructor_;                    ///< the instructor's radio-link panel (F2)
  std::vector<LinkCommand> instructor_commands_;  ///< given in the panel, for the next step
  std::vector<Event> events_;
  std::vector<Event> frame_events_;  ///< events of the steps since the last view update
  uint32_t frame_buttons_ = 0;       ///< buttons pressed since the last view update
  double audio_time_ = 0.0;
  bool muted_before_pause_ = false;
  bool quit_ = false;
  int restarts_ = 0;
  double pending_ = 0.0;  ///< simulated time the wall clock owes (s)
  Clock::time_point last_step_clock_;
  Clock::time_point last_frame_clock_;
  RunTimings timings_;
};

}  // namespace rcvsim
