#pragma once
/// @file version.h
/// The baker's version, written into logs and stats.

namespace nav::bake {

/// navbake's version string, "major.minor.patch".
const char* versionString();

}  // namespace nav::bake
