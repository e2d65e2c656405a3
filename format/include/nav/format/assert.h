#pragma once
/// @file assert.h
/// NAV_ASSERT: checks of internal invariants (programmer errors, never bad input: bad input is
/// an InvalidInput status or Error). In the format, runtime and bake modules alike.
///
/// A failed check calls the assert handler with the expression's text, the file and the line.
/// The default handler prints "file:line: assertion failed: expression" to stderr and aborts;
/// setAssertHandler() installs another one (a test's, or an engine's crash reporter). A handler
/// that returns lets the code go on past the broken invariant, so only tests should do that.
///
/// The checks are compiled in when NDEBUG is not defined (debug builds), or when
/// NAV_ENABLE_ASSERTS is defined before this header is included; otherwise NAV_ASSERT
/// evaluates nothing.
///
/// Threading: the handler is one process-wide atomic pointer: setAssertHandler and a failing
/// NAV_ASSERT are safe from any thread; a handler may be called on several threads at once.

namespace nav {

/// Called when NAV_ASSERT fails: the failed expression as written, its file and line.
using AssertHandler = void (*)(const char* expression, const char* file, int line);

/// Makes `handler` the one NAV_ASSERT calls; null restores the default (print and abort).
/// Returns the handler it replaces (never null).
AssertHandler setAssertHandler(AssertHandler handler) noexcept;

/// Calls the current handler for a failed NAV_ASSERT (what the macro expands to).
void assertFailed(const char* expression, const char* file, int line) noexcept;

}  // namespace nav

#if !defined(NDEBUG) || defined(NAV_ENABLE_ASSERTS)
/// Checks an internal invariant: when `condition` is false, calls the assert handler.
#define NAV_ASSERT(condition) ((condition) ? static_cast<void>(0) : ::nav::assertFailed(#condition, __FILE__, __LINE__))
#else
/// Checks an internal invariant (compiled out: NDEBUG without NAV_ENABLE_ASSERTS).
#define NAV_ASSERT(condition) static_cast<void>(sizeof(condition))
#endif
