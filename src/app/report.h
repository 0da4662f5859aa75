// The instructor's report of an attempt (docs/report-schema.md): report.json, the recording
// and a self-contained report.html in one folder; and the summary `rcvsim score` keeps of each.
#pragma once

#include <string>

#include "app_paths.h"
#include "json_values.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

class Attempt;

/// Where Debian's Chart.js is, which every page rcvsim writes inlines.
std::string chartJsPath();
/// report.json's content for the attempt.
Json reportJson(const Attempt& attempt);
/// The numbers of a report without its plots, map and events: what `rcvsim score` tabulates.
Json scoreSummary(const Json& report);
/// Writes `dir`/report.json, run.rec (unless the attempt replays a recording) and report.html.
Status writeReportFolder(const std::string& dir, const Attempt& attempt, const AppPaths& paths);

}  // namespace rcvsim
