#include "training_session.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <future>
#include <mutex>

#include "expert.h"
#include "rcvsim/core/log.h"
#include "rcvsim/input/bindings.h"
#include "rcvsim/sim/build_cost.h"
#include "report.h"
#include "run_inputs.h"
#include "run_report.h"
#include "summary.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// a headless run without --seconds stops here, if its scenario has not ended first (s)
constexpr double kHeadlessSeconds = 10.0;

// who drives, as the screens name it
std::string driverLabel(const AppOptions& options, const std::string& autopilot) {
  if (options.replay_path) return "replay";
  return autopilot.empty() ? "" : "autopilot";
}

}  // namespace

Result<std::unique_ptr<TrainingSession>> TrainingSession::create(const AppOptions& options,
                                                                 const AppPaths& paths) {
  Result<TraineeContext> trainee = traineeContext(options, paths);
  if (!trainee) return trainee.errors();
  return create(options, paths, std::move(trainee).value());
}

Result<std::unique_ptr<TrainingSession>> TrainingSession::create(const AppOptions& given,
                                                                 const AppPaths& paths,
                                                                 TraineeContext trainee,
                                                                 Display* display) {
  AppOptions options = given;
  if (const Exercise* exercise = trainee.currentExercise())
    options.scenario_path = exercise->scenario;
  std::optional<Recording> replay;
  std::string vehicle_text;
  if (options.replay_path) {
    Result<Recording> loaded = readRecording(*options.replay_path);
    if (!loaded) return loaded.errors();
    replay = std::move(loaded).value();
  }
  Result<Scenario> scenario = replay ? replayScenario(*replay, *options.replay_path, paths)
                                     : loadRunScenario(options, paths, vehicle_text);
  if (!scenario) return scenario.errors();
  std::unique_ptr<TrainingSession> session(
      new TrainingSession(options, std::move(scenario).value()));
  TrainingSession& s = *session;
  s.paths_ = paths;
  s.replay_ = std::move(replay);
  s.trainee_ = std::move(trainee);
  Recording& header = s.plan_.header;
  header.seed = s.scenario_.sim.seed;
  header.step_hz = s.scenario_.sim.step_hz;
  header.scenario_name = scenarioFileName(s.scenario_);
  header.scenario_folder = s.scenario_.base_dir;
  header.scenario_text = s.scenario_.source_text;
  header.vehicle_text = s.replay_ ? s.replay_->vehicle_text : vehicle_text;
  if (!options.quiet) {
    std::printf("scenario     %s (%s)\n", s.scenario_.name.c_str(),
                s.scenario_.source_path.c_str());
    if (const Exercise* e = s.trainee_.currentExercise())
      std::printf("exercise     %s: %s (%s)\n", s.trainee_.course->name.c_str(), e->name.c_str(),
                  e->id.c_str());
    if (!s.trainee_.trainee.empty())
      std::printf("trainee      %s, records in %s\n", s.trainee_.trainee.c_str(),
                  s.trainee_.records->where().c_str());
  }
  if (Status prepared = s.prepare(paths, display); !prepared) return prepared.errors();
  return session;
}

TrainingSession::~TrainingSession() {
  // the attempts' reviews draw on the screens, so they go first
  review_.reset();
}

// the driver, the window and its input, the first attempt, the views and the sound
Status TrainingSession::prepare(const AppPaths& paths, Display* display) {
  // in a window with no autopilot the trainee drives; without a window an autopilot must
  windowed_ = !options_.headless && !options_.no_render;
  plan_.scenario = &scenario_;
  plan_.replay = replay_ ? &*replay_ : nullptr;
  plan_.autopilot = options_.autopilot.empty() && !windowed_ ? "flipflop" : options_.autopilot;
  // a replay runs as long as it was recorded; a headless run 10 s unless told; a window until
  // the trainee quits, unless told
  const double seconds = options_.seconds.value_or(windowed_ ? 1e9 : kHeadlessSeconds);
  plan_.steps =
      replay_ ? replay_->frame_count
              : static_cast<uint64_t>(std::llround(std::min(seconds, 1e9) * scenario_.sim.step_hz));
  plan_.expert_time_s = expertTime(scenario_);
  // the driver and the bindings are checked before any window opens, so bad input costs none
  if (Result<std::unique_ptr<Autopilot>> driver = makeDriver(plan_.autopilot, plan_.replay);
      !driver)
    return driver.errors();
  Result<std::optional<InputConfig>> bindings = windowBindings(options_, paths, windowed_);
  if (!bindings) return bindings.errors();
  Result<std::unique_ptr<Screens>> screens =
      Screens::open(options_, paths, scenario_, windowed_, bindings.value(),
                    driverLabel(options_, plan_.autopilot), display);
  if (!screens) return screens.errors();
  screens_ = std::move(screens).value();
  Result<std::unique_ptr<Attempt>> attempt = buildAttempt(1);
  if (!attempt) return attempt.errors();
  attempt_ = std::move(attempt).value();
  if (Status views = screens_->openViews(paths, attempt_->simulation()); !views)
    return views.errors();
  if (Status sound = screens_->openSound(paths); !sound) return sound.errors();
  clock_.emplace(attempt_->simulation().stepSeconds());
  // a window opens on the briefing; a replay, a headless run or --skip-briefing drive at once
  const bool brief = windowed_ && !replay_ && !options_.skip_briefing;
  muted_before_pause_ = options_.mute;
  if (options_.station) {
    Result<std::unique_ptr<StationBridge>> station = StationBridge::start(
        *options_.station, options_.station_clients, paths, scenario_, attempt_->simulation());
    if (!station) return station.errors();
    station_ = std::move(station).value();
    if (TrainingUi* training = screens_->training())
      training->setStation("Instructor's station: " + station_->server().url() +
                           (station_->token().empty() ? "" : "\ntoken " + station_->token()));
  }
  enterPhase(brief ? SessionPhase::Briefing : SessionPhase::Driving);
  return Ok{};
}

// the attempt's simulation, on a worker thread with a progress bar in the window when its
// estimated build time is long, with a line per stage on the terminal
Result<std::unique_ptr<Attempt>> TrainingSession::buildAttempt(int number) {
  const BuildCost cost = estimateBuildCost(scenario_);
  const auto owned = [&](Result<std::unique_ptr<Attempt>> made) {
    if (made) made.value()->setOwner(ownerOf(trainee_));
    return made;
  };
  if (cost.seconds <= BuildLimits{}.warn_seconds) return owned(Attempt::create(plan_, number));
  std::printf("building     %s: about %.0f s\n", scenario_.name.c_str(), cost.seconds);
  std::mutex mutex;
  std::string stage = "terrain";
  double fraction = 0;
  const BuildProgress progress = [&](const std::string& name, double done) {
    std::printf("building     %s (%.0f %%)\n", name.c_str(), 100 * done);
    std::fflush(stdout);
    const std::lock_guard<std::mutex> lock(mutex);
    stage = name;
    fraction = done;
  };
  if (!windowed_ || !screens_->ui()) return owned(Attempt::create(plan_, number, progress));
  const Clock::time_point start = Clock::now();
  auto job =
      std::async(std::launch::async, [&] { return Attempt::create(plan_, number, progress); });
  while (job.wait_for(std::chrono::milliseconds(40)) != std::future_status::ready) {
    pollEvents();  // the window stays responsive; a quit takes effect once it is built
    const std::lock_guard<std::mutex> lock(mutex);
    // between stages the bar moves on with the clock, never past the estimate's end
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    screens_->drawLoading(stage, std::max(fraction, std::min(0.95, elapsed / cost.seconds)));
  }
  return owned(job.get());
}

// the folder the next attempt's report goes to: --report DIR for the first, DIR-2, DIR-3 for
// the ones after it; else runs/<scenario>-<time>; never one an earlier attempt wrote
std::string TrainingSession::nextReportFolder() const {
  std::string base = options_.report_dir.value_or("");
  if (base.empty()) {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    base = "runs/" + fs::path(scenarioFileName(scenario_)).stem().string() + "-" + stamp;
  }
  const auto taken = [&](const std::string& folder) {
    std::error_code ec;
    const bool ours = std::any_of(ended_.begin(), ended_.end(),
                                  [&](const EndedAttempt& a) { return a.report_folder == folder; });
    // an explicit --report folder may be written again by a new run; runs/ folders never are
    return ours || (!options_.report_dir && fs::exists(folder, ec));
  };
  std::string folder = base;
  for (int n = 2; taken(folder); ++n) folder = base + "-" + std::to_string(n);
  return folder;
}

// the attempt ends: a window run keeps its report and recording, and says where
void TrainingSession::endAttempt(Interruption how) {
  if (!attempt_->reportFolder().empty()) return;  // ended before, and kept
  attempt_->interrupt(how);
  EndedAttempt ended{attempt_->number(), attempt_->resultName(), attempt_->assessment().total, ""};
  if (windowRun()) {
    const std::string folder = nextReportFolder();
    if (Status s = writeReportFolder(folder, *attempt_, paths_); !s)
      logWarning("the attempt's report could not be written: " + s.describeErrors());
    else
      ended.report_folder = folder;
    attempt_->setReportFolder(folder);
    std::printf("attempt %d    %s, score %.1f: %s/report.html\n", ended.number,
                ended.result.c_str(), ended.score, folder.c_str());
    std::fflush(stdout);
  }
  recordAttempt();
  ended_.push_back(ended);
}

namespace {

// the end screen's line on the exercise's standard
std::string standardLine(const PassStandard& pass, bool passed) {
  char figure[32];
  std::snprintf(figure, sizeof figure, "%.0f", pass.min_score);
  std::string wanted = std::string("objectives met and a score of at least ") + figure;
  for (const auto& [skill, at_least] : pass.min_skills) {
    std::snprintf(figure, sizeof figure, "%.0f", at_least);
    wanted += std::string(", ") + skill + " at least " + figure;
  }
  return (passed ? "Passed the exercise: " : "Not passed yet: the exercise asks for ") + wanted;
}

}  // namespace

// a trainee's attempt goes to the records with its report and recording, whole or not at all
void TrainingSession::recordAttempt() {
  // an attempt left on its briefing was never driven: nothing of the trainee's to keep
  if (!trainee_.records || replay_ || attempt_->simulation().stepCount() == 0) return;
  const AttemptRecord record = recordOf(*attempt_, trainee_, reportJson(*attempt_).dump(2) + "\n");
  if (Status stored = trainee_.records->addAttempt(record); !stored) {
    logWarning("the attempt could not be recorded: " + stored.describeErrors());
    return;
  }
  ++recorded_;
  const Exercise* exercise = trainee_.currentExercise();
  passed_ = record.passed;
  standard_ = exercise ? standardLine(exercise->pass, record.passed) : "";
  next_exercise_ = nullptr;
  if (exercise && record.passed)
    if (Result<std::vector<AttemptRecord>> theirs =
            trainee_.records->attempts({record.trainee, record.course, "", false}))
      next_exercise_ = nextExercise(*trainee_.course, theirs.value(), exercise->id);
  std::printf("recorded     %s, %s: %s, score %.1f%s\n", record.trainee.c_str(),
              exercise ? exercise->name.c_str() : "free practice", record.result.c_str(),
              record.score, exercise ? (record.passed ? ", passed" : ", not passed") : "");
  if (const size_t waiting = trainee_.records->waiting())
    std::printf("records      %zu attempt%s waiting for the server, kept on this station\n",
                waiting, waiting == 1 ? "" : "s");
  std::fflush(stdout);
}

// the instructor's notes typed at the end screen: kept with the attempt in the records, its
// report.json and its page
void TrainingSession::saveNotes() {
  attempt_->setNotes(typed_notes_);
  if (!attempt_->reportFolder().empty())
    if (Status s = writeReportFolder(attempt_->reportFolder(), *attempt_, paths_); !s)
      logWarning("the notes could not be written into the report: " + s.describeErrors());
  if (trainee_.records && attempt_->simulation().stepCount() > 0)
    if (Status s = trainee_.records->setNotes(attempt_->id(), typed_notes_); !s)
      logWarning("the notes could not be kept in the records: " + s.describeErrors());
  std::printf("notes        kept with attempt %d\n", attempt_->number());
  std::fflush(stdout);
}

// the same scenario from its start: a new attempt, recording and HUD; the one left mid-run is
// kept as abandoned
void TrainingSession::restart() {
  endAttempt(Interruption::Abandoned);
  Result<std::unique_ptr<Attempt>> attempt = buildAttempt(attempt_->number() + 1);
  if (!attempt) {
    logWarning("the scenario could not be built again; the session ends");
    quit_ = true;
    return;
  }
  attempt_ = std::move(attempt).value();
  frame_events_.clear();
  pending_buttons_ = 0;
  held_control_.reset();
  screens_->newAttempt();
  if (station_) station_->newAttempt();
  ++restarts_;
  enterPhase(SessionPhase::Driving);
}

void TrainingSession::startReview() {
  const std::string title = scenario_.name + "  attempt " + std::to_string(attempt_->number()) +
                            " (" + attempt_->resultName() + ")";
  Result<std::unique_ptr<Review>> review =
      Review::create(*screens_, scenario_, attempt_->recording(), title, std::nullopt);
  if (!review) {
    logWarning("the attempt cannot be reviewed: " + review.describeErrors());
    return;
  }
  review_ = std::move(review).value();
  review_->setNotes(attempt_->notes());
}

int TrainingSession::finish(const AppPaths& paths) {
  endAttempt(Interruption::Stopped);
  printSummary(*attempt_, screens_->timings(), options_);
  if (Status written = writeOutputs(*attempt_, *screens_, options_, paths, !windowRun());
      !written) {
    for (const Error& e : written.errors())
      std::fprintf(stderr, "rcvsim: %s\n", e.describe().c_str());
    return kExitError;
  }
  (void)replayMatches(*attempt_);  // says how a replay ended
  return runExitCode(*attempt_);
}

}  // namespace rcvsim
