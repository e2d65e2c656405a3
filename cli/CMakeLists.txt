# The command-line tools. cli/common holds what every tool shares: exit codes, one-line errors,
# the BakeConfig's JSON and docs table.
add_library(nav_cli_common STATIC
  common/cli_common.cpp
  common/config_json.cpp
  common/config_table.cpp
  common/diff_svg.cpp
  common/loaded_nav.cpp
  common/mesh_export.cpp
  common/nav_json.cpp
  common/query_pairs.cpp
  common/tile_diff.cpp
)
target_include_directories(nav_cli_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(nav_cli_common PUBLIC nav::format CLI11::CLI11 nlohmann_json::nlohmann_json)
nav_target_warnings(nav_cli_common)

# The part of cli/common that links nav::bake, for the tools that bake (navinspect does not).
add_library(nav_cli_bake STATIC common/stats_json.cpp)
target_link_libraries(nav_cli_bake PUBLIC nav_cli_common nav::bake)
nav_target_warnings(nav_cli_bake)

add_executable(navbake
  navbake/main.cpp
  navbake/options.cpp
  navbake/progress.cpp
  navbake/run_bake.cpp
)
target_link_libraries(navbake PRIVATE nav_cli_bake)
nav_target_warnings(navbake)

add_executable(navinspect
  navinspect/main.cpp
  navinspect/cmd_diff.cpp
  navinspect/cmd_export.cpp
  navinspect/cmd_info.cpp
  navinspect/cmd_query.cpp
)
target_link_libraries(navinspect PRIVATE nav_cli_common nav::runtime)
nav_target_warnings(navinspect)

add_executable(navbench
  navbench/main.cpp
  navbench/bench_bake.cpp
  navbench/bench_crowd.cpp
  navbench/crowd_report.cpp
  navbench/crowd_scenarios.cpp
  navbench/detour_crowd.cpp
  navbench/obstacle_run.cpp
  navbench/obstacle_scenario.cpp
  navbench/bench_hotswap.cpp
  navbench/bench_obstacles.cpp
  navbench/bench_query.cpp
  navbench/recast_solo.cpp
)
target_link_libraries(navbench PRIVATE nav_cli_common nav::bake nav::runtime nav::crowd nav::dynamic)
nav_target_warnings(navbench)
# Recast/Detour/DetourCrowd (Debian's librecast-dev, no CMake package of its own) for `navbench
# bake --recast`, the side-by-side comparison with Recast's solo bake, and `navbench crowd
# --engine detour`, DetourCrowd on the same scenarios. Optional: without it navbench builds and
# both say what to install.
option(NAV_WITH_RECAST "build navbench bake --recast when librecast-dev is installed" ON)
if(NAV_WITH_RECAST)
  find_path(NAV_RECAST_INCLUDE_DIR Recast.h PATH_SUFFIXES recastnavigation)
  find_library(NAV_RECAST_LIBRARY Recast)
  find_library(NAV_DETOUR_LIBRARY Detour)
  find_library(NAV_DETOUR_CROWD_LIBRARY DetourCrowd)
endif()
set(NAV_HAVE_RECAST OFF)
set(NAV_HAVE_RECAST OFF PARENT_SCOPE)
if(NAV_WITH_RECAST AND NAV_RECAST_INCLUDE_DIR AND NAV_RECAST_LIBRARY AND NAV_DETOUR_LIBRARY AND NAV_DETOUR_CROWD_LIBRARY)
  set(NAV_HAVE_RECAST ON)
  set(NAV_HAVE_RECAST ON PARENT_SCOPE)
  target_include_directories(navbench SYSTEM PRIVATE ${NAV_RECAST_INCLUDE_DIR})
  target_link_libraries(navbench PRIVATE ${NAV_RECAST_LIBRARY} ${NAV_DETOUR_CROWD_LIBRARY} ${NAV_DETOUR_LIBRARY})
  # The package version goes into the report: Debian's build is older than the reference's.
  execute_process(COMMAND dpkg-query -W -f=\${Version} librecast-dev OUTPUT_VARIABLE NAV_RECAST_VERSION
                  ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT NAV_RECAST_VERSION)
    set(NAV_RECAST_VERSION "unknown version")
  endif()
  target_compile_definitions(navbench PRIVATE NAV_HAVE_RECAST=1 NAV_RECAST_VERSION="${NAV_RECAST_VERSION}")
  message(STATUS "navbench: Recast/Detour found (${NAV_RECAST_LIBRARY}): navbench bake --recast and crowd --engine detour available")
else()
  message(STATUS "navbench: librecast-dev not found: navbench bake --recast and crowd --engine detour unavailable")
endif()

install(TARGETS navbake navinspect navbench RUNTIME DESTINATION bin)
