// The progress pages (`rcvsim records report --out DIR`): DIR/index.html, one self-contained
// page with Chart.js and the records inlined, shows the class as trainees by exercises, one
// trainee's history (score and each skill over time, the criteria they lose points on most,
// their time), and two trainees side by side or a trainee against the expert runs; each attempt's
// own report under DIR/attempts/<id>/ links back to its trainee's history.
#pragma once

#include <string>
#include <vector>

#include "app_paths.h"
#include "json_values.h"
#include "rcvsim/core/result.h"
#include "rcvsim/records/course.h"
#include "rcvsim/records/records.h"

namespace rcvsim {

/// What the progress page draws: the courses, the roster and every attempt (its report's
/// page and the expert run's time when its report has them).
Json progressJson(const std::vector<TraineeRecord>& trainees,
                  const std::vector<AttemptRecord>& attempts, const std::vector<Course>& courses);
/// Writes DIR/index.html and, for each attempt stored with its files, DIR/attempts/<id>/ with
/// its report.json, run.rec and report.html.
Status writeProgressPages(const std::string& dir, const std::vector<TraineeRecord>& trainees,
                          const std::vector<AttemptRecord>& attempts,
                          const std::vector<Course>& courses, const AppPaths& paths);

}  // namespace rcvsim
