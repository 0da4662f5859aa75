// The library's one way to tell the user something outside a Result: a hook the app sets.
// Library code never prints to stderr itself.
#pragma once

#include <string>

namespace rcvsim {

/// How much a message matters.
enum class LogLevel { Info, Warning };

/// Receives every message; the default one discards them (the app installs a printer).
using LogHandler = void (*)(LogLevel level, const std::string& message);

/// Installs `handler` (null restores the default) and returns the previous one.
LogHandler setLogHandler(LogHandler handler);
/// Passes a message to the installed handler.
void log(LogLevel level, const std::string& message);
/// log(LogLevel::Warning, message).
inline void logWarning(const std::string& message) {
  log(LogLevel::Warning, message);
}

}  // namespace rcvsim
