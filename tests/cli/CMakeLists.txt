# Tests of the command-line tools (tag [cli]). They run the built tools in <build>/cli (navbake,
# navbench, navinspect). Two executables, one per way of running a tool: navbake_run.h and
# inspect_support.h each define nav::test::ToolRun, readText and lineCount (lineCount counts
# differently), so their tests cannot share one executable.
#
# nav_tests_cli, the tests that run tools through navbake_run.h:
#   navbake_*     navbake's command line, [cli][navbake]: exit codes and one-line errors on bad
#                 input, the output left untouched on failure, options and config precedence,
#                 stats, progress, incremental; and the BakeConfig <-> JSON mapping it uses
#   navbench_*    navbench bake: its JSON fields and timings, [cli][navbake][bench], and its
#                 scheduling figures (--tile-size, slowest_tile_ms), [cli][bench][schedule];
#                 navbench crowd on the baked plaza: every scenario, the replay file, bad
#                 input, [cli][bench][crowd]; the same with --engine detour (DetourCrowd on
#                 Recast's navmesh of plaza.glb) and its errors, [cli][bench][crowd][detour];
#                 navbench obstacles on the baked plaza: its JSON, no path through an
#                 obstacle, no failed query, bad input, [cli][bench][obstacles]
#   robustness_*  navbake on hostile input (docs/robustness.md), [cli][robustness]: assimp's
#                 broken glTF files, empty, random and truncated files, NaN and degenerate
#                 triangles, a partly usable level, SIGKILL at random moments over an existing
#                 .nav, and a level too large for its cell size; the fuzzers' hand-made .nav
#                 (tests/fuzz) is the "existing good output"
nav_add_test(nav_tests_cli
  SOURCES
    navbake_run.cpp
    navbake_config_json_test.cpp
    navbake_config_table_test.cpp
    navbake_errors_test.cpp
    navbake_options_test.cpp
    navbench_bake_test.cpp
    navbench_schedule_test.cpp
    navbench_crowd_test.cpp
    navbench_crowd_detour_test.cpp
    navbench_obstacles_test.cpp
    robustness_process.cpp
    robustness_support.cpp
    robustness_assimp_test.cpp
    robustness_inputs_test.cpp
    robustness_crash_test.cpp
    robustness_limits_test.cpp
  LIBS nav_test_seeds nav_cli_bake nav::bake nav::format nlohmann_json::nlohmann_json)
foreach(tool navbake navbench navinspect)
  if(TARGET ${tool})
    add_dependencies(nav_tests_cli ${tool})
  endif()
endforeach()
# navbench was built with Recast/Detour (cli/CMakeLists.txt found librecast-dev): the --recast
# and --engine detour tests check the comparison; without it, they check the one-line error
# instead (and skip the DetourCrowd runs with a warning).
if(NAV_HAVE_RECAST)
  target_compile_definitions(nav_tests_cli PRIVATE NAV_EXPECT_RECAST=1)
endif()

# nav_tests_cli_inspect, the tests that run tools through inspect_support.h:
#   inspect_*         navinspect info, diff and export on .nav files written from hand-made tiles;
#                     the exports are loaded with assimp, [cli][inspect]
#   query_tools_test  navinspect query, navbench query and navbench hotswap on .nav files written
#                     from the hand-made grid levels of tests/runtime, [cli][query]
nav_add_test(nav_tests_cli_inspect
  SOURCES
    inspect_support.cpp
    inspect_info_test.cpp
    inspect_diff_test.cpp
    inspect_export_test.cpp
    inspect_baked_test.cpp
    query_tools_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/runtime/service_fixture.cpp
  LIBS nav_test_tiles nav::runtime nlohmann_json::nlohmann_json assimp::assimp)
target_include_directories(nav_tests_cli_inspect PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
foreach(tool navbake navinspect navbench)
  if(TARGET ${tool})
    add_dependencies(nav_tests_cli_inspect ${tool})
  endif()
endforeach()

nav_check_test_sources()
