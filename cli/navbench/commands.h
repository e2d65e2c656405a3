#pragma once
/// @file commands.h
/// navbench's benchmarks, one file each; main.cpp registers them in this order.

#include "cli_common.h"

namespace nav::cli {

// Each function adds its subcommand to `app` and returns it with its runner. Add new ones
// here and in main.cpp.

/// `navbench query FILE.nav --pairs PAIRS [--threads N] [--repeat R] [--json]`: query latency and throughput (bench_query.cpp).
Subcommand addBenchQuery(CLI::App& app);
/// `navbench hotswap A.nav --with B.nav [--threads N] [--seconds S] [--json]`: queries while tiles swap (bench_hotswap.cpp).
Subcommand addBenchHotswap(CLI::App& app);

/// `navbench crowd LEVEL.nav --scenario NAME --agents N [--ticks T] [--dt S] [--engine navbake|detour]
/// [--level LEVEL.glb] [--replay-out FILE] [--json]`: a crowd scenario's tick times, overlaps, arrivals,
/// in the navbake Crowd or DetourCrowd (bench_crowd.cpp, detour_crowd.h).
Subcommand addBenchCrowd(CLI::App& app);

/// `navbench obstacles LEVEL.nav [--obstacles N] [--hz H] [--seconds S] [--threads K] [--json]`:
/// swinging boxes cut into the mesh each frame, update times, checked queries (bench_obstacles.cpp).
Subcommand addBenchObstacles(CLI::App& app);

/// `navbench bake LEVEL ...`: median bake time and per-stage times (bench_bake.cpp).
Subcommand addBenchBake(CLI::App& app);

}  // namespace nav::cli
