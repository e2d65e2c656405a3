#pragma once
/// @file version.h
/// The runtime library's version, for logs and bug reports.

namespace nav::runtime {

/// navbake's version string, "major.minor.patch".
const char* versionString();

}  // namespace nav::runtime
