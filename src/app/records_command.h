// `rcvsim records`: the training records from the command line. Lists trainees, attempts and
// course progress; exports them as CSV, JSON or xAPI statements; writes the progress pages;
// imports an attempt folder from another station; sets an attempt's notes; deletes a trainee.
#pragma once

#include <string>
#include <vector>

#include "app_paths.h"
#include "json_values.h"
#include "rcvsim/core/result.h"
#include "rcvsim/records/records.h"

namespace rcvsim {

/// Runs `rcvsim records ARGS`; returns the exit status (2 for bad arguments or records that
/// cannot be opened, 1 when an output cannot be written).
int recordsCommand(const std::vector<std::string>& args, const AppPaths& paths);
/// Its usage text.
const char* recordsUsage();

/// The attempts as CSV: a row each, with its sub-scores, every text cell quoted.
std::string attemptsCsv(const std::vector<AttemptRecord>& attempts);
/// One attempt as JSON, its sub-scores and criteria with it (no files): the records export's
/// and the progress page's rows.
Json attemptJson(const AttemptRecord& attempt);
/// The records as JSON (schema "rcvsim-records"): the roster and every attempt with its
/// sub-scores and criteria.
Json recordsJson(const std::vector<TraineeRecord>& trainees,
                 const std::vector<AttemptRecord>& attempts);
/// An attempt as an xAPI 1.0.3 statement: the trainee as the actor (an account at `home_page`),
/// the verb passed, failed, completed or attempted, the exercise as the object, the result's
/// scaled score, success, completion and ISO 8601 duration, the sub-scores and criteria as
/// extensions.
Json xapiStatement(const AttemptRecord& attempt, const std::string& home_page);
/// The ISO 8601 duration of `seconds` ("PT1M12.5S").
std::string isoDuration(double seconds);

/// An attempt folder as a record: its report.json (the attempt's id, trainee, course, scenario,
/// result and scores) and its run.rec; `trainee` names the driver when the report has none.
/// Errors name the file and the field.
Result<AttemptRecord> attemptFromFolder(const std::string& folder, const std::string& trainee);

}  // namespace rcvsim
