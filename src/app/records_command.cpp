#include "records_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "csv.h"
#include "options.h"
#include "progress_pages.h"
#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/records/course.h"
#include "rcvsim/sim/recording.h"
#include "run_inputs.h"
#include "training_records.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

// where xAPI statements say the trainees' accounts and the activities are, unless told
constexpr const char* kDefaultHomePage = "https://rcvsim.invalid";
// an attempt folder's report.json holds the run's series: megabytes, not more
constexpr size_t kMaxReportBytes = size_t(64) << 20;
// the skills an attempt is scored on, as the assessment names them
const char* const kSkills[] = {"safety", "precision", "time", "camera"};

struct RecordsOptions {
  std::string command;                       ///< list, export, report, import, notes, delete
  std::vector<std::string> operands;         ///< import's folder; notes' id and text
  std::optional<std::string> records;        ///< --records
  std::string trainee;                       ///< --trainee
  std::vector<std::string> courses;          ///< --course, any number
  std::string format;                        ///< --format
  std::string out;                           ///< --out
  std::string home_page = kDefaultHomePage;  ///< --home-page
};

Result<RecordsOptions> parseRecordsOptions(const std::vector<std::string>& args) {
  RecordsOptions o;
  std::vector<Error> errors;
  const auto fail = [&](const std::string& field, const std::string& message) {
    errors.push_back(Error{"", 0, 0, field, message});
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string* value = a == "--records"     ? &o.records.emplace()
                         : a == "--trainee"   ? &o.trainee
                         : a == "--format"    ? &o.format
                         : a == "--out"       ? &o.out
                         : a == "--home-page" ? &o.home_page
                         : a == "--course"    ? &o.courses.emplace_back()
                                              : nullptr;
    if (value) {
      if (i + 1 == args.size()) {
        fail(a, "needs a value");
        break;
      }
      *value = args[++i];
    } else if (a.starts_with("--")) {
      fail(shortened(a), "unknown flag");
    } else if (o.command.empty()) {
      o.command = a;
    } else {
      o.operands.push_back(a);
    }
  }
  const std::map<std::string, size_t> operand_counts = {
      {"list", 0}, {"export", 0}, {"report", 0}, {"import", 1}, {"notes", 2}, {"delete", 0}};
  const auto known = operand_counts.find(o.command);
  if (o.command.empty()) {
    fail("records", "says what to do: list, export, report, import, notes or delete");
  } else if (known == operand_counts.end()) {
    fail("records", std::string("unknown command ") + quote(shortened(o.command)));
  } else if (o.operands.size() != known->second) {
    fail(o.command, std::string("takes ") + std::to_string(known->second) + " operand(s), not " +
                        std::to_string(o.operands.size()));
  }
  if (o.command == "export" && o.format != "csv" && o.format != "json" && o.format != "xapi")
    fail("--format", "is csv, json or xapi");
  if ((o.command == "export" || o.command == "report") && o.out.empty())
    fail("--out", "names where to write");
  if (o.command == "delete" && o.trainee.empty()) fail("--trainee", "names whom to delete");
  if (!o.trainee.empty())
    if (const std::string problem = traineeNameProblem(o.trainee); !problem.empty())
      fail("--trainee", problem);
  if (!errors.empty()) return errors;
  return o;
}

int printErrors(const std::vector<Error>& errors) {
  for (const Error& e : errors) std::fprintf(stderr, "rcvsim records: %s\n", e.describe().c_str());
  return kExitBadInput;
}

// the courses named with --course, else the shipped ones
Result<std::vector<Course>> coursesOf(const RecordsOptions& o, const AppPaths& paths) {
  const std::vector<std::string> files = o.courses.empty() ? tomlFilesIn(paths.courses) : o.courses;
  std::vector<Course> courses;
  for (const std::string& file : files) {
    Result<Course> course = loadCourse(file);
    if (!course) return course.errors();
    courses.push_back(std::move(course).value());
  }
  return courses;
}

// "1 attempt", "3 attempts"
std::string counted(size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

std::string shortId(const std::string& id) {
  return id.substr(0, 8);
}

// the trainees, their attempts and where each stands with every course they have tried
int list(RecordStore& store, const RecordsOptions& o, const AppPaths& paths) {
  Result<std::vector<TraineeRecord>> trainees = store.trainees();
  if (!trainees) return printErrors(trainees.errors());
  Result<std::vector<AttemptRecord>> attempts = store.attempts({o.trainee, "", "", false});
  if (!attempts) return printErrors(attempts.errors());
  Result<std::vector<Course>> courses = coursesOf(o, paths);
  if (!courses) return printErrors(courses.errors());
  std::printf("records      %s (schema %d): %s, %s", store.where().c_str(), recordsSchemaVersion(),
              counted(trainees->size(), "trainee").c_str(),
              counted(attempts->size(), "attempt").c_str());
  if (store.waiting()) std::printf(", %zu waiting for the server", store.waiting());
  std::printf("\n");
  for (const TraineeRecord& t : trainees.value()) {
    if (!o.trainee.empty() && t.name != o.trainee) continue;
    std::vector<AttemptRecord> theirs;
    for (const AttemptRecord& a : attempts.value())
      if (a.trainee == t.name) theirs.push_back(a);
    std::printf("\ntrainee      %s (since %s): %s\n", t.name.c_str(), t.added_at.c_str(),
                counted(theirs.size(), "attempt").c_str());
    for (const AttemptRecord& a : theirs)
      std::printf("  %s  %-8s  %-28s  %-9s  %5.1f  %-10s  %s\n", a.started_at.c_str(),
                  shortId(a.id).c_str(),
                  (a.exercise.empty() ? a.scenario_name : a.course + "/" + a.exercise).c_str(),
                  a.result.c_str(), a.score, a.passed ? "passed" : "-", a.station.c_str());
    for (const Course& c : courses.value()) {
      const bool tried = std::any_of(theirs.begin(), theirs.end(),
                                     [&](const AttemptRecord& a) { return a.course == c.id; });
      if (!tried) continue;
      std::printf("  course %s:\n", c.name.c_str());
      for (const ExerciseProgress& p : courseProgress(c, theirs)) {
        char best[32] = "";
        if (p.best_score) std::snprintf(best, sizeof best, ", best %.1f", *p.best_score);
        std::printf("    %-18s %-7s %d attempt%s%s\n", p.exercise->id.c_str(),
                    exerciseStateName(p.state), p.attempts, p.attempts == 1 ? "" : "s", best);
      }
    }
  }
  return kExitSuccess;
}

Json skillsJson(const AttemptRecord& a) {
  Json skills = Json::object();
  for (const auto& [skill, score] : a.skills) skills[skill] = score;
  return skills;
}

Json criteriaJson(const AttemptRecord& a) {
  Json out = Json::array();
  for (const CriterionScore& c : a.criteria)
    out.push_back({{"metric", c.metric},
                   {"skill", c.skill},
                   {"actual", finiteJson(c.actual)},
                   {"score", finiteJson(c.score)}});
  return out;
}

std::string activityId(const AttemptRecord& a, const std::string& home_page) {
  if (!a.course.empty()) return home_page + "/courses/" + a.course + "/" + a.exercise;
  return home_page + "/scenarios/" + fs::path(a.scenario_file).stem().string();
}

std::string verbOf(const AttemptRecord& a) {
  const bool ended = a.result != "abandoned" && a.result != "stopped";
  if (a.passed) return a.exercise.empty() ? "completed" : "passed";
  return ended ? "failed" : "attempted";
}

int exportRecords(RecordStore& store, const RecordsOptions& o) {
  Result<std::vector<AttemptRecord>> attempts = store.attempts({o.trainee, "", "", false});
  if (!attempts) return printErrors(attempts.errors());
  std::string text;
  if (o.format == "csv") {
    text = attemptsCsv(attempts.value());
  } else if (o.format == "json") {
    Result<std::vector<TraineeRecord>> trainees = store.trainees();
    if (!trainees) return printErrors(trainees.errors());
    text = recordsJson(trainees.value(), attempts.value()).dump(2) + "\n";
  } else {
    Json statements = Json::array();
    for (const AttemptRecord& a : attempts.value())
      statements.push_back(xapiStatement(a, o.home_page));
    text = statements.dump(2) + "\n";
  }
  if (Status s = writeFileAtomically(o.out, text); !s) {
    printErrors(s.errors());
    return kExitError;
  }
  std::printf("exported     %s as %s to %s\n", counted(attempts->size(), "attempt").c_str(),
              o.format.c_str(), o.out.c_str());
  return kExitSuccess;
}

int report(RecordStore& store, const RecordsOptions& o, const AppPaths& paths) {
  Result<std::vector<TraineeRecord>> trainees = store.trainees();
  if (!trainees) return printErrors(trainees.errors());
  Result<std::vector<AttemptRecord>> attempts = store.attempts({o.trainee, "", "", true});
  if (!attempts) return printErrors(attempts.errors());
  Result<std::vector<Course>> courses = coursesOf(o, paths);
  if (!courses) return printErrors(courses.errors());
  if (Status s =
          writeProgressPages(o.out, trainees.value(), attempts.value(), courses.value(), paths);
      !s) {
    printErrors(s.errors());
    return kExitError;
  }
  std::printf("progress     %s/index.html: %s, %s\n", o.out.c_str(),
              counted(trainees->size(), "trainee").c_str(),
              counted(attempts->size(), "attempt").c_str());
  return kExitSuccess;
}

int import(RecordStore& store, const RecordsOptions& o, const AppPaths& paths) {
  Result<AttemptRecord> attempt = attemptFromFolder(o.operands[0], o.trainee);
  if (!attempt) return printErrors(attempt.errors());
  Result<std::vector<Course>> courses = coursesOf(o, paths);
  if (!courses) return printErrors(courses.errors());
  for (const Course& c : courses.value())
    if (const Exercise* e = c.id == attempt->course ? c.exercise(attempt->exercise) : nullptr)
      attempt->passed = meetsStandard(e->pass, attempt.value());
  Result<std::vector<AttemptRecord>> there = store.attempts({"", "", attempt->id, false});
  if (!there) return printErrors(there.errors());
  if (Status s = store.addAttempt(attempt.value()); !s) return printErrors(s.errors());
  std::printf("%s     %s: %s's %s, %s, score %.1f\n", there->empty() ? "imported" : "had     ",
              shortId(attempt->id).c_str(), attempt->trainee.c_str(),
              attempt->scenario_name.c_str(), attempt->result.c_str(), attempt->score);
  return kExitSuccess;
}

int notes(RecordStore& store, const RecordsOptions& o) {
  // an attempt is named by its id or the id's start, as list prints it
  Result<std::vector<AttemptRecord>> all = store.attempts({o.trainee, "", "", false});
  if (!all) return printErrors(all.errors());
  std::vector<const AttemptRecord*> named;
  for (const AttemptRecord& a : all.value())
    if (a.id.starts_with(o.operands[0])) named.push_back(&a);
  if (named.size() != 1)
    return printErrors(
        {Error{"", 0, 0, "notes",
               named.empty() ? std::string("no attempt has the id ") + quote(o.operands[0])
                             : quote(o.operands[0]) + " starts " + std::to_string(named.size()) +
                                   " attempts' ids: give more of it"}});
  if (Status s = store.setNotes(named[0]->id, o.operands[1]); !s) return printErrors(s.errors());
  std::printf("notes        set on %s (%s's %s)\n", shortId(named[0]->id).c_str(),
              named[0]->trainee.c_str(), named[0]->scenario_name.c_str());
  return kExitSuccess;
}

int deleteTrainee(RecordStore& store, const RecordsOptions& o) {
  Result<std::vector<AttemptRecord>> theirs = store.attempts({o.trainee, "", "", false});
  if (!theirs) return printErrors(theirs.errors());
  Result<std::vector<TraineeRecord>> trainees = store.trainees();
  if (!trainees) return printErrors(trainees.errors());
  if (std::none_of(trainees->begin(), trainees->end(),
                   [&](const TraineeRecord& t) { return t.name == o.trainee; }))
    return printErrors({Error{"", 0, 0, "--trainee", quote(o.trainee) + " is not on the roster"}});
  if (Status s = store.deleteTrainee(o.trainee); !s) return printErrors(s.errors());
  std::printf("deleted      %s and %s of theirs\n", o.trainee.c_str(),
              counted(theirs->size(), "attempt").c_str());
  return kExitSuccess;
}

std::string textAt(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

double numberAt(const Json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

}  // namespace

const char* recordsUsage() {
  return "usage: rcvsim records [--records PATH|URL] COMMAND\n"
         "  list [--trainee NAME] [--course FILE]      trainees, attempts, course progress\n"
         "  export --format csv|json|xapi --out FILE [--trainee NAME] [--home-page URL]\n"
         "  report --out DIR [--trainee NAME] [--course FILE]   the progress pages\n"
         "  import FOLDER [--trainee NAME]             an attempt's report folder, from a\n"
         "                                             station that could not send it\n"
         "  notes ID TEXT                              the instructor's notes on an attempt\n"
         "  delete --trainee NAME                      a trainee and every attempt of theirs\n"
         "  The records are --records (a file, or postgresql://...), else\n"
         "  $XDG_DATA_HOME/rcvsim/records.db (~/.local/share/rcvsim/records.db).\n";
}

std::string isoDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
  const long minutes = long(seconds / 60);
  char text[48];
  if (minutes > 0)
    std::snprintf(text, sizeof text, "PT%ldM%.2fS", minutes, seconds - 60.0 * double(minutes));
  else
    std::snprintf(text, sizeof text, "PT%.2fS", seconds);
  return text;
}

std::string attemptsCsv(const std::vector<AttemptRecord>& attempts) {
  std::vector<Json> header = {
      "id",       "trainee",       "course",       "exercise", "scenario_file",
      "scenario", "scenario_hash", "vehicle_hash", "station",  "started_at",
      "ended_at", "duration_s",    "result",       "score",    "passed"};
  for (const char* skill : kSkills) header.push_back(skill);
  header.push_back("notes");
  std::string out;
  for (const Json& h : header) {
    if (!out.empty()) out += ',';
    out += h.get<std::string>();
  }
  out += "\n";
  for (const AttemptRecord& a : attempts) {
    std::vector<Json> row = {a.id,
                             a.trainee,
                             a.course,
                             a.exercise,
                             a.scenario_file,
                             a.scenario_name,
                             a.scenario_hash,
                             a.vehicle_hash,
                             a.station,
                             a.started_at,
                             a.ended_at,
                             finiteJson(a.duration_s),
                             a.result,
                             finiteJson(a.score),
                             a.passed};
    const Json skills = skillsJson(a);
    for (const char* skill : kSkills) row.push_back(skills.value(skill, Json(nullptr)));
    row.push_back(a.notes);
    out += csvRow(row);
  }
  return out;
}

Json attemptJson(const AttemptRecord& a) {
  return {{"id", a.id},
          {"trainee", a.trainee},
          {"course", a.course},
          {"exercise", a.exercise},
          {"scenario_file", a.scenario_file},
          {"scenario", a.scenario_name},
          {"scenario_hash", a.scenario_hash},
          {"vehicle_hash", a.vehicle_hash},
          {"station", a.station},
          {"started_at", a.started_at},
          {"ended_at", a.ended_at},
          {"duration_s", finiteJson(a.duration_s)},
          {"result", a.result},
          {"score", finiteJson(a.score)},
          {"passed", a.passed},
          {"skills", skillsJson(a)},
          {"criteria", criteriaJson(a)},
          {"notes", a.notes}};
}

Json recordsJson(const std::vector<TraineeRecord>& trainees,
                 const std::vector<AttemptRecord>& attempts) {
  Json roster = Json::array();
  for (const TraineeRecord& t : trainees)
    roster.push_back({{"name", t.name}, {"added_at", t.added_at}});
  Json rows = Json::array();
  for (const AttemptRecord& a : attempts) rows.push_back(attemptJson(a));
  return {{"schema", "rcvsim-records"},
          {"version", recordsSchemaVersion()},
          {"trainees", roster},
          {"attempts", rows}};
}

Json xapiStatement(const AttemptRecord& a, const std::string& home_page) {
  const std::string verb = verbOf(a);
  const std::string extension = home_page + "/xapi/";
  const std::string name = a.exercise.empty() ? a.scenario_name : a.exercise;
  Json context_activities = Json::object();
  if (!a.course.empty())
    context_activities["parent"] =
        Json::array({{{"id", home_page + "/courses/" + a.course}, {"objectType", "Activity"}}});
  return {
      {"id", a.id},
      {"version", "1.0.3"},
      {"actor",
       {{"objectType", "Agent"},
        {"name", a.trainee},
        {"account", {{"homePage", home_page}, {"name", a.trainee}}}}},
      {"verb", {{"id", "http://adlnet.gov/expapi/verbs/" + verb}, {"display", {{"en-US", verb}}}}},
      {"object",
       {{"objectType", "Activity"},
        {"id", activityId(a, home_page)},
        {"definition",
         {{"name", {{"en-US", a.scenario_name}}},
          {"description", {{"en-US", name + " (" + a.scenario_file + ")"}}},
          {"type", "http://adlnet.gov/expapi/activities/simulation"}}}}},
      {"result",
       {{"score",
         {{"scaled", finiteJson(a.score / 100.0)},
          {"raw", finiteJson(a.score)},
          {"min", 0},
          {"max", 100}}},
        {"success", a.passed},
        {"completion", a.result != "abandoned" && a.result != "stopped"},
        {"duration", isoDuration(a.duration_s)},
        {"extensions",
         {{extension + "result", a.result},
          {extension + "skills", skillsJson(a)},
          {extension + "criteria", criteriaJson(a)}}}}},
      {"context",
       {{"platform", "rcvsim"},
        {"contextActivities", context_activities},
        {"extensions",
         {{extension + "station", a.station},
          {extension + "scenario-hash", a.scenario_hash},
          {extension + "vehicle-hash", a.vehicle_hash},
          {extension + "notes", a.notes}}}}},
      {"timestamp", a.started_at}};
}

Result<AttemptRecord> attemptFromFolder(const std::string& folder, const std::string& trainee) {
  const std::string report_path = folder + "/report.json";
  Result<std::string> text = readFileLimited(report_path, kMaxReportBytes, "report");
  if (!text) return text.errors();
  const Json report = Json::parse(text.value(), nullptr, false);
  const auto fail = [&](const std::string& field, const std::string& message) {
    return Error{report_path, 0, 0, field, message};
  };
  if (!report.is_object() || report.value("schema", "") != "rcvsim-report")
    return fail("schema", "not an rcvsim report");
  AttemptRecord a;
  a.id = textAt(report, "attempt_id");
  if (a.id.empty())
    return fail("attempt_id", "missing: the report was written before attempts had ids");
  const Json owner = report.value("trainee", Json(nullptr));
  a.trainee = trainee.empty() ? textAt(owner, "name") : trainee;
  if (a.trainee.empty())
    return fail("trainee", "the attempt has no trainee: name one with --trainee");
  if (const std::string problem = traineeNameProblem(a.trainee); !problem.empty())
    return fail("trainee", problem);
  a.course = textAt(owner, "course");
  a.exercise = textAt(owner, "exercise");
  const Json scenario = report.value("scenario", Json::object());
  a.scenario_file = textAt(scenario, "file");
  a.scenario_name = textAt(scenario, "name");
  a.started_at = textAt(report, "started_at");
  a.result = textAt(report, "result");
  if (a.result.empty()) return fail("result", "missing");
  a.notes = textAt(report, "notes");
  const Json score = report.value("score", Json::object());
  a.score = numberAt(score, "total");
  for (const char* skill : kSkills)
    if (score.contains("skills") && score["skills"].is_object() &&
        score["skills"].value(skill, Json(nullptr)).is_number())
      a.skills.emplace_back(skill, score["skills"][skill].get<double>());
  for (const Json& c : report.value("criteria", Json::array()))
    a.criteria.push_back(
        {textAt(c, "metric"), textAt(c, "skill"), numberAt(c, "actual"), numberAt(c, "score")});
  a.duration_s = numberAt(report.value("metrics", Json::object()), "time_s");
  a.passed = a.result == "success";  // the course's standard, when it is known, decides
  a.report_json = text.value();
  const std::string recording_path = folder + "/run.rec";
  Result<Recording> recording = readRecording(recording_path);
  if (!recording) return recording.errors();
  a.scenario_hash = contentHash(recording->scenario_text);
  a.vehicle_hash = contentHash(recording->vehicle_text);
  a.recording = formatRecording(recording.value());
  a.station = textAt(report, "station");
  a.ended_at = textAt(report, "ended_at");
  return a;
}

int recordsCommand(const std::vector<std::string>& args, const AppPaths& paths) {
  Result<RecordsOptions> options = parseRecordsOptions(args);
  if (!options) {
    printErrors(options.errors());
    std::fputs(recordsUsage(), stderr);
    return kExitBadInput;
  }
  const RecordsOptions& o = options.value();
  AppOptions app;
  app.records = o.records;
  Result<std::shared_ptr<RecordStore>> opened = openAppRecords(app);
  if (!opened) return printErrors(opened.errors());
  RecordStore& store = *opened.value();
  if (o.command == "list") return list(store, o, paths);
  if (o.command == "export") return exportRecords(store, o);
  if (o.command == "report") return report(store, o, paths);
  if (o.command == "import") return import(store, o, paths);
  if (o.command == "notes") return notes(store, o);
  return deleteTrainee(store, o);
}

}  // namespace rcvsim
