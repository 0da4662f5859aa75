// `rcvsim score`: the assessment computed again from recordings, many at once, into one table.
#pragma once

#include <string>
#include <vector>

#include "app_paths.h"

namespace rcvsim {

/// `rcvsim score [--out PREFIX] [--jobs N] FILE.rec...`: replays each recording without drawing,
/// assesses it exactly as the live run was, one process per core, and writes PREFIX.csv and
/// PREFIX.json (default prefix "scores"); returns the exit status (2 when a file is bad).
int scoreRecordings(const std::vector<std::string>& args, const AppPaths& paths);
/// The usage line of `rcvsim score`.
const char* scoreUsage();

}  // namespace rcvsim
