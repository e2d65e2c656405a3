# The command-line tools. cli/common holds what every tool shares: exit codes, one-line errors.
add_library(nav_cli_common STATIC
  common/cli_common.cpp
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

add_executable(navbake
  navbake/main.cpp
  navbake/options.cpp
  navbake/progress.cpp
  navbake/run_bake.cpp
)
target_link_libraries(navbake PRIVATE nav_cli_common nav::bake)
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
  navbench/bench_hotswap.cpp
  navbench/bench_query.cpp
)
target_link_libraries(navbench PRIVATE nav_cli_common nav::bake nav::runtime)
nav_target_warnings(navbench)

install(TARGETS navbake navinspect navbench RUNTIME DESTINATION bin)
