// A course (courses/*.toml, courses/REFERENCE.md): modules of exercises, each a scenario with the
// standard that passes it, the exercises that must be passed first and how many attempts it
// allows. What a trainee may do next follows from the course and their records.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/result.h"
#include "rcvsim/records/records.h"

namespace rcvsim {

/// What passes an exercise: the scenario's objectives met, and these scores reached.
struct PassStandard {
  double min_score = 0.0;                    ///< the total score at least this (0..100)
  std::map<std::string, double> min_skills;  ///< a sub-score ("safety") at least this
};

/// One exercise of a course.
struct Exercise {
  std::string id;        ///< unique in the course ("yard")
  std::string name;      ///< as the trainee reads it
  std::string scenario;  ///< the scenario file, resolved against the course's folder
  PassStandard pass;     ///< what passes it
  std::vector<std::string> prerequisites;  ///< the exercises passed before it can be tried
  int max_attempts = 0;                    ///< attempts allowed before it closes; 0: no limit
};

/// A module: exercises under one heading.
struct CourseModule {
  std::string name;                 ///< "Familiarisation"
  std::vector<Exercise> exercises;  ///< in the order they are taken
};

/// A whole course.
struct Course {
  std::string id;                     ///< its id in the records (the file's `id`, or its stem)
  std::string name;                   ///< as shown
  std::string description;            ///< what it trains
  std::string file;                   ///< the file it was read from
  std::vector<CourseModule> modules;  ///< in order
  /// The exercise of that id, if the course has one.
  const Exercise* exercise(const std::string& id) const;
  /// Every exercise, module by module.
  std::vector<const Exercise*> exercises() const;
};

/// Parses a course; `folder` resolves its scenario paths. Errors carry file, line, column and
/// the field; every scenario must exist; ids are unique and every `requires` names one.
Result<Course> parseCourse(const std::string& text, const std::string& file,
                           const std::string& folder);
/// Reads a course file.
Result<Course> loadCourse(const std::string& path);

/// Whether an attempt meets an exercise's standard: its objectives met (a success) and its
/// scores at least the standard's.
bool meetsStandard(const PassStandard& pass, const AttemptRecord& attempt);

/// The exercises `exercise` requires, as a trainee reads them ("hurdle, gap, stepfield").
std::string prerequisitesText(const Exercise& exercise);

/// Where a trainee stands with one exercise.
enum class ExerciseState : uint8_t {
  Locked,  ///< an exercise it requires is not passed yet
  Open,    ///< may be tried
  Passed,  ///< passed (it may be tried again)
  Closed,  ///< its attempts are spent without a pass
};
/// Name of a state ("locked").
const char* exerciseStateName(ExerciseState state);

/// An exercise as a trainee stands with it.
struct ExerciseProgress {
  const Exercise* exercise = nullptr;  ///< the course's exercise
  ExerciseState state = ExerciseState::Locked;
  int attempts = 0;                  ///< tried so far
  std::optional<double> best_score;  ///< the best score of those attempts
};

/// Every exercise of the course as the trainee stands with it, from their attempts at it.
std::vector<ExerciseProgress> courseProgress(const Course& course,
                                             const std::vector<AttemptRecord>& attempts);
/// The first open exercise after `after` (empty: from the start) that is not passed; none when
/// there is none.
const Exercise* nextExercise(const Course& course, const std::vector<AttemptRecord>& attempts,
                             const std::string& after = "");

}  // namespace rcvsim
