#include "rcvsim/core/assert.h"

#include <cstdio>
#include <cstdlib>

namespace rcvsim {

namespace {

void abortWithMessage(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: rcvsim assertion `%s` failed: %s\n", file, line, condition, message);
  std::abort();
}

AssertHandler g_handler = abortWithMessage;

}  // namespace

AssertHandler setAssertHandler(AssertHandler handler) {
  AssertHandler previous = g_handler;
  g_handler = handler ? handler : abortWithMessage;
  return previous;
}

void assertFailed(const char* condition, const char* message, const char* file, int line) {
  g_handler(condition, message, file, line);
}

}  // namespace rcvsim
