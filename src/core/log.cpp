#include "rcvsim/core/log.h"

namespace rcvsim {

namespace {

// library code has no say over where text goes: without an app's handler, nothing is printed
void discard(LogLevel, const std::string&) {}

LogHandler g_handler = discard;

}  // namespace

LogHandler setLogHandler(LogHandler handler) {
  LogHandler previous = g_handler;
  g_handler = handler ? handler : discard;
  return previous;
}

void log(LogLevel level, const std::string& message) {
  g_handler(level, message);
}

}  // namespace rcvsim
