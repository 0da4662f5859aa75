#include "training_records.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "expert.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/core/quote.h"
#include "run_inputs.h"

namespace rcvsim {

namespace {

// the XDG data folder: $XDG_DATA_HOME, else ~/.local/share
std::string dataFolder() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && xdg[0] == '/')
    return std::string(xdg) + "/rcvsim";
  const char* home = std::getenv("HOME");
  return std::string(home && home[0] ? home : ".") + "/.local/share/rcvsim";
}

}  // namespace

std::string contentHash(const std::string& text) {
  StateHasher h;
  h.addBytes(text.data(), text.size());
  return hashToHex(h.value());
}

std::vector<std::string> tomlFilesIn(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(folder, ec))
    if (e.is_regular_file(ec) && e.path().extension() == ".toml")
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string recordsLocation(const AppOptions& options) {
  return options.records.value_or(dataFolder() + "/records.db");
}

std::string outboxFolder() {
  return dataFolder() + "/outbox";
}

Result<std::shared_ptr<RecordStore>> openAppRecords(const AppOptions& options) {
  Result<std::unique_ptr<RecordStore>> store =
      openRecords(recordsLocation(options), outboxFolder());
  if (!store) return store.errors();
  return std::shared_ptr<RecordStore>(std::move(store).value());
}

Result<const Exercise*> chooseExercise(const Course& course,
                                       const std::vector<AttemptRecord>& attempts,
                                       const std::string& id) {
  if (id.empty()) {
    if (const Exercise* next = nextExercise(course, attempts)) return next;
    return Error{course.file, 0, 0, "--course", "every exercise open to this trainee is passed"};
  }
  const Exercise* chosen = course.exercise(id);
  if (!chosen)
    return Error{course.file, 0, 0, "--exercise", "the course has no exercise " + quote(id)};
  for (const ExerciseProgress& p : courseProgress(course, attempts)) {
    if (p.exercise != chosen) continue;
    if (p.state == ExerciseState::Locked) {
      return Error{course.file, 0, 0, "--exercise",
                   quote(id) + " is locked: pass " + prerequisitesText(*chosen) + " first"};
    }
    if (p.state == ExerciseState::Closed)
      return Error{course.file, 0, 0, "--exercise",
                   quote(id) + " is closed: its " + std::to_string(chosen->max_attempts) +
                       " attempts are spent"};
  }
  return chosen;
}

Result<TraineeContext> traineeContext(const AppOptions& options, const AppPaths& paths) {
  TraineeContext context;
  if (options.trainee.empty()) return context;
  context.trainee = options.trainee;
  Result<std::shared_ptr<RecordStore>> records = openAppRecords(options);
  if (!records) return records.errors();
  context.records = std::move(records).value();
  if (!options.course_path) return context;
  Result<Course> course = loadRunCourse(*options.course_path, paths);
  if (!course) return course.errors();
  context.course = std::make_shared<const Course>(std::move(course).value());
  Result<std::vector<AttemptRecord>> attempts =
      context.records->attempts({context.trainee, context.course->id, "", false});
  if (!attempts) return attempts.errors();
  Result<const Exercise*> exercise =
      chooseExercise(*context.course, attempts.value(), options.exercise);
  if (!exercise) return exercise.errors();
  context.exercise = exercise.value()->id;
  return context;
}

AttemptOwner ownerOf(const TraineeContext& context) {
  AttemptOwner owner;
  owner.trainee = context.trainee;
  if (const Exercise* e = context.currentExercise())
    owner.course = context.course->id, owner.course_name = context.course->name,
    owner.exercise = e->id, owner.exercise_name = e->name;
  return owner;
}

AttemptRecord recordOf(const Attempt& attempt, const TraineeContext& context,
                       const std::string& report_json) {
  const Assessment& a = attempt.assessment();
  const Scenario& scenario = attempt.scenario();
  const Recording recording = attempt.recording();
  AttemptRecord r;
  r.id = attempt.id();
  r.trainee = context.trainee;
  if (context.course) r.course = context.course->id, r.exercise = context.exercise;
  r.scenario_file = scenarioFileName(scenario);
  r.scenario_name = scenario.name;
  r.scenario_hash = contentHash(scenario.source_text);
  r.vehicle_hash = contentHash(recording.vehicle_text);
  r.station = stationName();
  r.started_at = attempt.startedAt();
  r.ended_at = utcNow();
  r.duration_s = attempt.simulation().time();
  r.result = attempt.resultName();
  r.score = a.total;
  for (int s = 0; s < kSkillCount; ++s)
    if (a.skills[size_t(s)]) r.skills.emplace_back(skillName(Skill(s)), *a.skills[size_t(s)]);
  for (const CriterionResult& c : a.criteria)
    r.criteria.push_back({metricName(c.def.metric), skillName(c.def.skill), c.actual, c.score});
  const Exercise* exercise = context.currentExercise();
  r.passed = exercise ? meetsStandard(exercise->pass, r) : r.result == "success";
  r.notes = attempt.notes();
  r.report_json = report_json;
  r.recording = formatRecording(recording);
  return r;
}

}  // namespace rcvsim
