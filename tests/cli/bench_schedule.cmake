# navbench bake's scheduling figures (tag [cli][bench][schedule]): --tile-size, slowest_tile_ms.
nav_add_test(nav_tests_cli_bench_schedule
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/navbake_run.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bench_schedule.cpp
  LIBS nav::format nlohmann_json::nlohmann_json)
if(TARGET navbench)
  add_dependencies(nav_tests_cli_bench_schedule navbench)
endif()
