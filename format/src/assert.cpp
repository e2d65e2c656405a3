/// @file assert.cpp
/// The process-wide NAV_ASSERT handler (assert.h) and the default one: print, then abort.

#include "nav/format/assert.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace nav {
namespace {

void printAndAbort(const char* expression, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, expression);
  std::fflush(stderr);
  std::abort();
}

std::atomic<AssertHandler> currentHandler{&printAndAbort};

}  // namespace

AssertHandler setAssertHandler(AssertHandler handler) noexcept {
  return currentHandler.exchange(handler != nullptr ? handler : &printAndAbort);
}

void assertFailed(const char* expression, const char* file, int line) noexcept {
  currentHandler.load()(expression, file, line);
}

}  // namespace nav
