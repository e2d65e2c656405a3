# Tests of nav::dynamic (tag [dynamic]), in one executable (it links nav::bake to bake the
# sample levels in memory; nav::dynamic itself never does).
#   obstacle_world_test   the ObstacleWorld on the baked plaza: paths round a box and a
#                         cylinder, a move, restoring the original tiles byte for byte, stale
#                         ids, bad input changing nothing, the update interval, memory,
#                         query threads while 8 obstacles move ([concurrency]), [dynamic][obstacles]
#   obstacle_levels_test  navbench obstacles' scenario on the generated levels and the five
#                         ../shared levels (skipped when absent): no path through an obstacle,
#                         no failed query, the original bytes back, [dynamic][obstacles][levels]
# obstacle_fixture.cpp bakes the levels; the scenario is cli/navbench's own code.
nav_add_test(nav_tests_dynamic
  SOURCES
    obstacle_fixture.cpp
    obstacle_world_test.cpp
    obstacle_levels_test.cpp
    ${PROJECT_SOURCE_DIR}/cli/navbench/obstacle_scenario.cpp
    ${PROJECT_SOURCE_DIR}/cli/navbench/obstacle_run.cpp
  LIBS nav::dynamic nav::bake nav::format)
target_include_directories(nav_tests_dynamic PRIVATE ${PROJECT_SOURCE_DIR}/cli/navbench)

nav_check_test_sources()
