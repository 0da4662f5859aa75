// The app's side of the training records: where they are kept, who is training on which
// exercise of which course, and an attempt as the records keep it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app_paths.h"
#include "attempt.h"
#include "options.h"
#include "rcvsim/records/course.h"
#include "rcvsim/records/records.h"

namespace rcvsim {

/// Who is training, and on what: the records an attempt goes to, the course and exercise it
/// belongs to. An empty trainee records nothing.
struct TraineeContext {
  std::string trainee;                   ///< who drives
  std::shared_ptr<RecordStore> records;  ///< where their attempts go
  std::shared_ptr<const Course> course;  ///< the course, when the attempt is an exercise of one
  std::string exercise;                  ///< the exercise's id in it
  /// The exercise, when there is one.
  const Exercise* currentExercise() const { return course ? course->exercise(exercise) : nullptr; }
};

/// The hash the records keep of a file's text (16 hex digits, the state hash's FNV).
std::string contentHash(const std::string& text);
/// The .toml files in `folder`, sorted: the shipped courses, the shipped scenarios.
std::vector<std::string> tomlFilesIn(const std::string& folder);

/// Where the records are: --records, else $XDG_DATA_HOME/rcvsim/records.db (by default
/// ~/.local/share/rcvsim/records.db).
std::string recordsLocation(const AppOptions& options);
/// Where a station keeps the attempts a records server has not received yet.
std::string outboxFolder();
/// Opens the records the options name (see recordsLocation).
Result<std::shared_ptr<RecordStore>> openAppRecords(const AppOptions& options);

/// The exercise of `course` a trainee with `attempts` takes: `id` when given (refused while it
/// is locked or closed, saying why), else their next open one.
Result<const Exercise*> chooseExercise(const Course& course,
                                       const std::vector<AttemptRecord>& attempts,
                                       const std::string& id);
/// The context of --trainee, --course and --exercise: the records opened, the course read and
/// the exercise chosen; none without --trainee.
Result<TraineeContext> traineeContext(const AppOptions& options, const AppPaths& paths);

/// Whose an attempt of this context is.
AttemptOwner ownerOf(const TraineeContext& context);

/// An ended attempt as the records keep it, with its report and recording; `report_json` is the
/// report.json the attempt's report folder holds.
AttemptRecord recordOf(const Attempt& attempt, const TraineeContext& context,
                       const std::string& report_json);

}  // namespace rcvsim
