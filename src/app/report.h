// The instructor's report of a run (docs/report-schema.md): report.json, the recording and a
// self-contained report.html in one folder; and the summary `rcvsim score` keeps of each run.
#pragma once

#include <string>

#include "app_paths.h"
#include "json_values.h"
#include "rcvsim/core/result.h"
#include "rcvsim/sim/assessment.h"

namespace rcvsim {

class Session;

/// report.json's content for the session's run, assessed as `assessment`.
Json reportJson(const Session& session, const Assessment& assessment);
/// The numbers of a report without its plots, map and events: what `rcvsim score` tabulates.
Json scoreSummary(const Json& report);
/// Writes `dir`/report.json, run.rec (unless the session replays a recording) and report.html.
Status writeReportFolder(const std::string& dir, const Session& session, const AppPaths& paths);
/// The folder a window run's report goes to when none is asked for: runs/<scenario>-<time>.
std::string defaultReportFolder(const Session& session);

}  // namespace rcvsim
