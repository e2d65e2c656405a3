#pragma once
/// @file commands.h
/// navinspect's subcommands, one file each; main.cpp registers them in this order.

#include "cli_common.h"

namespace nav::cli {

// Each function adds its subcommand to `app` and returns it with its runner. Add new ones
// here and in main.cpp.

}  // namespace nav::cli
