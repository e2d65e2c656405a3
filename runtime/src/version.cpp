/// @file version.cpp
/// The runtime library's version string.

#include "nav/runtime/version.h"

namespace nav::runtime {

const char* versionString() { return NAV_VERSION_STRING; }

}  // namespace nav::runtime
