# Tests of nav::dynamic (tag [dynamic]), in one executable. The tests bake sample levels in
# memory with nav::bake (a test may link the baker; nav::dynamic itself never does).
#   tile_cut_test         cutTile on hand-made flat tiles with known answers: areas, convexity,
#                         codes, heights, bad input, [dynamic][cut]
#   tile_cut_plaza_test   cutTile on the baked plaza: validation, prepareTile, paths round a cut
#                         box, 500 random footprints, [dynamic][cut][plaza]
#   obstacle_world_test   the ObstacleWorld on the baked plaza: paths round a box and a
#                         cylinder, a move, restoring the original tiles byte for byte, stale
#                         ids, bad input changing nothing, the update interval, memory,
#                         query threads while 8 obstacles move ([concurrency]), a path round a
#                         footprint on a tile corner (the funnel's near-apex side), the crossing
#                         test itself (XZ and the height along the segment), [dynamic][obstacles]
#   obstacle_levels_test  navbench obstacles' scenario on the generated levels and the five
#                         ../shared levels (skipped when absent): no path through an obstacle,
#                         no failed query, the original bytes back, [dynamic][obstacles][levels]
# obstacle_fixture.cpp bakes the obstacle tests' levels; their scenario is cli/navbench's own code.
nav_add_test(nav_tests_dynamic
  SOURCES
    tile_cut_checks.cpp
    tile_cut_test.cpp
    tile_cut_plaza_test.cpp
    obstacle_fixture.cpp
    obstacle_world_test.cpp
    obstacle_levels_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/sample_bake.cpp
    ${PROJECT_SOURCE_DIR}/cli/navbench/obstacle_scenario.cpp
    ${PROJECT_SOURCE_DIR}/cli/navbench/obstacle_run.cpp
  LIBS nav::dynamic nav::bake nav::format)
target_include_directories(nav_tests_dynamic PRIVATE ${PROJECT_SOURCE_DIR}/cli/navbench)

nav_check_test_sources()
