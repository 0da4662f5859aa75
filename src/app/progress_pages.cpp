#include "progress_pages.h"

#include <filesystem>

#include "rcvsim/core/files.h"
#include "records_command.h"
#include "report.h"
#include "report_page.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

// the page's address of a trainee's history, as the progress page reads it
std::string historyAnchor(const std::string& trainee) {
  std::string out = "#trainee=";
  for (const unsigned char c : trainee) {
    const bool plain = std::isalnum(c) || c == '-' || c == '_' || c == '.';
    char escaped[4];
    std::snprintf(escaped, sizeof escaped, "%%%02X", c);
    out += plain ? std::string(1, char(c)) : std::string(escaped);
  }
  return out;
}

std::string attemptFolder(const AttemptRecord& a) {
  return "attempts/" + a.id;
}

Json courseJson(const Course& c) {
  Json modules = Json::array();
  for (const CourseModule& m : c.modules) {
    Json exercises = Json::array();
    for (const Exercise& e : m.exercises) {
      Json skills = Json::object();
      for (const auto& [skill, at_least] : e.pass.min_skills) skills[skill] = at_least;
      exercises.push_back({{"id", e.id},
                           {"name", e.name},
                           {"scenario", fs::path(e.scenario).filename().string()},
                           {"min_score", e.pass.min_score},
                           {"min_skills", skills},
                           {"requires", e.prerequisites},
                           {"max_attempts", e.max_attempts}});
    }
    modules.push_back({{"name", m.name}, {"exercises", exercises}});
  }
  return {{"id", c.id}, {"name", c.name}, {"modules", modules}};
}

}  // namespace

Json progressJson(const std::vector<TraineeRecord>& trainees,
                  const std::vector<AttemptRecord>& attempts, const std::vector<Course>& courses) {
  Json roster = Json::array();
  for (const TraineeRecord& t : trainees)
    roster.push_back({{"name", t.name}, {"added_at", t.added_at}});
  Json course_list = Json::array();
  for (const Course& c : courses) course_list.push_back(courseJson(c));
  Json rows = Json::array();
  for (const AttemptRecord& a : attempts) {
    Json row = attemptJson(a);
    // the expert run's time, from the attempt's report
    row["expert_time_s"] = nullptr;
    if (!a.report_json.empty()) {
      const Json report = Json::parse(a.report_json, nullptr, false);
      if (report.is_object() && report.value("expert", Json(nullptr)).is_object())
        row["expert_time_s"] = report["expert"].value("time_s", Json(nullptr));
    }
    row["report"] = a.report_json.empty() ? Json(nullptr) : Json(attemptFolder(a) + "/report.html");
    rows.push_back(std::move(row));
  }
  // where each trainee stands with each exercise, as the launcher and --course decide it
  Json states = Json::object();
  for (const TraineeRecord& t : trainees) {
    std::vector<AttemptRecord> theirs;
    for (const AttemptRecord& a : attempts)
      if (a.trainee == t.name) theirs.push_back(a);
    for (const Course& c : courses)
      for (const ExerciseProgress& p : courseProgress(c, theirs))
        states[t.name][c.id][p.exercise->id] = exerciseStateName(p.state);
  }
  return {{"schema", "rcvsim-progress"}, {"generated_at", utcNow()}, {"states", states},
          {"courses", course_list},      {"trainees", roster},       {"attempts", rows}};
}

Status writeProgressPages(const std::string& dir, const std::vector<TraineeRecord>& trainees,
                          const std::vector<AttemptRecord>& attempts,
                          const std::vector<Course>& courses, const AppPaths& paths) {
  const std::string chart_js = chartJsPath();
  for (const AttemptRecord& a : attempts) {
    if (a.report_json.empty()) continue;
    Json report = Json::parse(a.report_json, nullptr, false);
    if (!report.is_object()) continue;  // kept as it came; the list still shows the attempt
    const std::string folder = dir + "/" + attemptFolder(a);
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) return Error{folder, 0, 0, "--out", "cannot create the folder: " + ec.message()};
    // the records' notes are the attempt's, whatever its report said when it was written
    report["notes"] = a.notes;
    if (Status s = writeFileAtomically(folder + "/report.json", report.dump(2) + "\n"); !s)
      return s;
    if (!a.recording.empty())
      if (Status s = writeFileAtomically(folder + "/run.rec", a.recording); !s) return s;
    report["progress_page"] = "../../index.html" + historyAnchor(a.trainee);
    if (Status s = writeReportPage(folder + "/report.html", report,
                                   paths.assets + "/report/report_template.html", chart_js);
        !s)
      return s;
  }
  return writeReportPage(dir + "/index.html", progressJson(trainees, attempts, courses),
                         paths.assets + "/report/progress_template.html", chart_js);
}

}  // namespace rcvsim
