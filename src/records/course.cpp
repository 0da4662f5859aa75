#include "rcvsim/records/course.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/core/toml_reader.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

// a course is a page or two of text
constexpr size_t kMaxCourseBytes = 1u << 20;
// a course of more exercises than this is a mistake, not a course
constexpr size_t kMaxExercises = 500;

// the skills a standard may name: the assessment's
const std::vector<std::string>& skillNames() {
  static const std::vector<std::string> names = {"safety", "precision", "time", "camera"};
  return names;
}

void readStandard(TomlTable& t, PassStandard& pass) {
  t.table("pass", [&](TomlTable& p) {
    p.number("score", pass.min_score, 0.0, 100.0);
    p.table("skills", [&](TomlTable& skills) {
      for (const std::string& skill : skillNames()) {
        double at_least = -1;
        skills.number(skill.c_str(), at_least, 0.0, 100.0);
        if (at_least >= 0) pass.min_skills[skill] = at_least;
      }
    });
  });
}

// one exercise; `before` holds the ids of the exercises before it in the course, the last of
// which is its prerequisite by default: a prerequisite comes before what requires it
Exercise readExercise(TomlTable& t, const std::string& folder, std::vector<std::string>& before) {
  Exercise e;
  t.require("id");
  t.string("id", e.id);
  const auto seen = [&](const std::string& id) {
    return std::find(before.begin(), before.end(), id) != before.end();
  };
  if (!e.id.empty() && seen(e.id)) t.fail("id", "two exercises have the id " + quote(e.id));
  t.require("scenario");
  t.string("scenario", e.scenario);
  t.string("name", e.name);
  if (e.name.empty()) e.name = e.id;
  readStandard(t, e.pass);
  if (t.has("requires"))
    t.strings("requires", [&](const std::string& id, size_t i) {
      if (!seen(id)) t.fail("requires", i, quote(id) + " is no exercise before this one");
      e.prerequisites.push_back(id);
    });
  else if (!before.empty())
    e.prerequisites.push_back(before.back());
  t.integer("attempts", e.max_attempts, 0, 1000);
  if (!e.scenario.empty()) {
    const fs::path path = (fs::path(folder) / e.scenario).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
      t.fail("scenario", "no scenario file at " + quote(path.string()));
    e.scenario = path.string();
  }
  before.push_back(e.id);
  return e;
}

}  // namespace

const Exercise* Course::exercise(const std::string& id) const {
  for (const CourseModule& m : modules)
    for (const Exercise& e : m.exercises)
      if (e.id == id) return &e;
  return nullptr;
}

std::vector<const Exercise*> Course::exercises() const {
  std::vector<const Exercise*> out;
  for (const CourseModule& m : modules)
    for (const Exercise& e : m.exercises) out.push_back(&e);
  return out;
}

Result<Course> parseCourse(const std::string& text, const std::string& file,
                           const std::string& folder) {
  Result<toml::table> doc = parseToml(text, file);
  if (!doc) return doc.errors();
  std::vector<Error> errors;
  TomlTable root(&doc.value(), "", file, errors);
  Course c;
  c.file = file;
  c.id = fs::path(file).stem().string();
  root.string("id", c.id);
  root.require("name");
  root.string("name", c.name);
  root.string("description", c.description);
  std::vector<std::string> before;
  size_t count = 0;
  root.require("modules");
  root.tables("modules", [&](TomlTable& m, size_t) {
    CourseModule module;
    m.require("name");
    m.string("name", module.name);
    count += m.arraySize("exercises");
    if (count > kMaxExercises) {
      m.fail("exercises", "a course has at most " + std::to_string(kMaxExercises) + " exercises");
      return;
    }
    m.tables("exercises", [&](TomlTable& t, size_t) {
      module.exercises.push_back(readExercise(t, folder, before));
    });
    c.modules.push_back(std::move(module));
  });
  root.finish();
  if (!errors.empty()) return errors;
  return c;
}

Result<Course> loadCourse(const std::string& path) {
  Result<std::string> text = readFileLimited(path, kMaxCourseBytes, "course file");
  if (!text) return text.errors();
  return parseCourse(text.value(), path, fs::path(path).parent_path().string());
}

bool meetsStandard(const PassStandard& pass, const AttemptRecord& attempt) {
  if (attempt.result != "success" || attempt.score < pass.min_score) return false;
  for (const auto& wanted : pass.min_skills) {
    const auto scored = std::find_if(attempt.skills.begin(), attempt.skills.end(),
                                     [&](const auto& s) { return s.first == wanted.first; });
    if (scored == attempt.skills.end() || scored->second < wanted.second) return false;
  }
  return true;
}

std::string prerequisitesText(const Exercise& exercise) {
  std::string text;
  for (const std::string& id : exercise.prerequisites) {
    if (!text.empty()) text += ", ";
    text += id;
  }
  return text;
}

const char* exerciseStateName(ExerciseState state) {
  switch (state) {
    case ExerciseState::Locked:
      return "locked";
    case ExerciseState::Open:
      return "open";
    case ExerciseState::Passed:
      return "passed";
    case ExerciseState::Closed:
      return "closed";
  }
  return "unknown";
}

std::vector<ExerciseProgress> courseProgress(const Course& course,
                                             const std::vector<AttemptRecord>& attempts) {
  std::vector<ExerciseProgress> out;
  std::set<std::string> passed;
  for (const Exercise* e : course.exercises()) {
    ExerciseProgress p;
    p.exercise = e;
    bool met = false;
    for (const AttemptRecord& a : attempts) {
      if (a.course != course.id || a.exercise != e->id) continue;
      ++p.attempts;
      p.best_score = std::max(p.best_score.value_or(a.score), a.score);
      met |= meetsStandard(e->pass, a);
    }
    const bool ready = std::all_of(e->prerequisites.begin(), e->prerequisites.end(),
                                   [&](const std::string& r) { return passed.count(r) > 0; });
    p.state = met                                                    ? ExerciseState::Passed
              : !ready                                               ? ExerciseState::Locked
              : e->max_attempts > 0 && p.attempts >= e->max_attempts ? ExerciseState::Closed
                                                                     : ExerciseState::Open;
    if (met) passed.insert(e->id);
    out.push_back(p);
  }
  return out;
}

const Exercise* nextExercise(const Course& course, const std::vector<AttemptRecord>& attempts,
                             const std::string& after) {
  bool past = after.empty();
  for (const ExerciseProgress& p : courseProgress(course, attempts)) {
    if (past && p.state == ExerciseState::Open) return p.exercise;
    past |= p.exercise->id == after;
  }
  return nullptr;
}

}  // namespace rcvsim
