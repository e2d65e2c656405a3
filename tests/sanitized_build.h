#pragma once
/// @file sanitized_build.h
/// Whether this test binary is built with a sanitizer (ASan, TSan, MSan), whose runtime replaces
/// malloc and slows every process: tests of the C library's allocator or of time limits adapt.

namespace nav::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace nav::test
