#pragma once
/// @file commands.h
/// navinspect's subcommands, one file each; main.cpp registers them in this order.

#include "cli_common.h"

namespace nav::cli {

// Each function adds its subcommand to `app` and returns it with its runner. Add new ones
// here and in main.cpp.

/// `navinspect info FILE.nav [--json]`: tiles, polygons, vertices, area, config (cmd_info.cpp).
Subcommand addInfo(CLI::App& app);
/// `navinspect diff A.nav B.nav [--json] [--svg FILE]`: tiles added/removed/changed (cmd_diff.cpp).
Subcommand addDiff(CLI::App& app);
/// `navinspect export FILE.nav -o mesh.obj|.gltf|.glb`: the navmesh as a mesh (cmd_export.cpp).
Subcommand addExport(CLI::App& app);
/// `navinspect query FILE.nav --pairs PAIRS [--extents X,Y,Z] [--smooth Q] [--json]`: a path per pair (cmd_query.cpp).
Subcommand addQueryCommand(CLI::App& app);

}  // namespace nav::cli
