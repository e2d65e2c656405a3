# navbake's command line (tag [cli][navbake]): exit codes and one-line errors on bad input, the
# output left untouched on failure, options and config precedence, stats, progress, incremental;
# and the BakeConfig <-> JSON mapping it uses. Runs the built tools: <build>/cli/navbake, navbench, navinspect.
nav_add_test(nav_tests_cli_navbake
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/navbake_run.cpp
    ${CMAKE_CURRENT_LIST_DIR}/navbake_config_json.cpp
    ${CMAKE_CURRENT_LIST_DIR}/navbake_errors.cpp
    ${CMAKE_CURRENT_LIST_DIR}/navbake_options.cpp
    ${CMAKE_CURRENT_LIST_DIR}/navbake_bench_bake.cpp
    ${CMAKE_CURRENT_LIST_DIR}/navbake_config_table.cpp
  LIBS nav_cli_bake nav::format nlohmann_json::nlohmann_json)
if(TARGET navbake)
  add_dependencies(nav_tests_cli_navbake navbake navbench navinspect)
endif()
# navbench was built with Recast/Detour (cli/CMakeLists.txt found librecast-dev): the --recast
# test checks the comparison; without it, the test checks the one-line error instead.
if(NAV_HAVE_RECAST)
  target_compile_definitions(nav_tests_cli_navbake PRIVATE NAV_EXPECT_RECAST=1)
endif()
