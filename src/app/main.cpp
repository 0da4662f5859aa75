// rcvsim: the simulator's entry point. It drives a scenario with the operator's input in a
// window, or headless with an autopilot or a recording, and prints a summary with the state
// hash. Physics runs at its fixed rate; frames are drawn from snapshots in between.
#include <cstdio>

#include "app_paths.h"
#include "check.h"
#include "interrupt.h"
#include "lobby_command.h"
#include "options.h"
#include "rcvsim/core/log.h"
#include "records_command.h"
#include "score.h"
#include "session.h"

namespace rcvsim {

namespace {

int printErrors(const std::vector<Error>& errors) {
  for (const Error& e : errors) std::fprintf(stderr, "rcvsim: %s\n", e.describe().c_str());
  return kExitBadInput;
}

void printLog(LogLevel level, const std::string& message) {
  if (level == LogLevel::Warning) std::fprintf(stderr, "rcvsim: warning: %s\n", message.c_str());
}

int run(const AppOptions& options, const AppPaths& paths) {
  installStopSignals();
  Result<std::unique_ptr<Session>> made = Session::create(options, paths);
  if (!made) return printErrors(made.errors());
  Session& session = *made.value();
  session.run();
  return session.finish(paths);
}

}  // namespace
}  // namespace rcvsim

int main(int argc, char** argv) {
  using namespace rcvsim;
  setLogHandler(printLog);
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args.front() == "score")
    return scoreRecordings({args.begin() + 1, args.end()}, findAppPaths());
  if (!args.empty() && args.front() == "station-lobby")
    return stationLobbyCommand({args.begin() + 1, args.end()}, findAppPaths());
  if (!args.empty() && args.front() == "records")
    return recordsCommand({args.begin() + 1, args.end()}, findAppPaths());
  Result<AppOptions> options = parseAppOptions(args);
  if (!options) {
    printErrors(options.errors());
    std::fputs(appUsage(), stderr);
    return kExitBadInput;
  }
  if (options->help) {
    std::fputs(appUsage(), stdout);
    return 0;
  }
  const AppPaths paths = findAppPaths();
  if (!options->check_paths.empty()) return checkFiles(options->check_paths, paths);
  return run(options.value(), paths);
}
