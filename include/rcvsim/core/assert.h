// Checks of programmer errors (a stale id, a non-finite setting, reading a failed Result), on
// in debug and sanitizer builds. A failed check calls the assert handler, which by default
// prints the condition and its place and aborts; tests and tools may install their own.
#pragma once

namespace rcvsim {

/// Called with the failed condition, a message, and where the check is.
using AssertHandler = void (*)(const char* condition, const char* message, const char* file,
                               int line);

/// Installs `handler` (null restores the default) and returns the previous one.
AssertHandler setAssertHandler(AssertHandler handler);
/// Reports a failed check through the installed handler.
void assertFailed(const char* condition, const char* message, const char* file, int line);

}  // namespace rcvsim

#ifdef RCVSIM_ENABLE_ASSERTS
#define RCVSIM_ASSERT(condition, message)                                              \
  do {                                                                                 \
    if (!(condition)) ::rcvsim::assertFailed(#condition, message, __FILE__, __LINE__); \
  } while (false)
#else
#define RCVSIM_ASSERT(condition, message) \
  do {                                    \
  } while (false && (condition))
#endif
