/// @file version.cpp
/// The baker's version string.

#include "nav/bake/version.h"

namespace nav::bake {

const char* versionString() { return NAV_VERSION_STRING; }

}  // namespace nav::bake
