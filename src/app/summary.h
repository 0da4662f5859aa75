// What a finished run prints and writes: the summary on the terminal, the JSON summary and the
// JUnit report (made in run_report.cpp), the instructor's report folder (report.cpp), the
// screenshot, the recording and the replay check.
#pragma once

#include "session.h"

namespace rcvsim {

/// Prints the run's figures, result and objectives.
void printSummary(const Session& session, const AppOptions& options);
/// Writes every output the options ask for, and a window run's report folder; the first error
/// stops it.
Status writeOutputs(Session& session, const AppOptions& options, const AppPaths& paths);
/// Whether a replay ended where its recording did (prints the verdict; true when no replay).
bool replayMatches(const Session& session);

}  // namespace rcvsim
