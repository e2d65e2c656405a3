# Tests of nav::dynamic (tag [dynamic]), in one executable. It links nav::bake to bake sample
# levels in memory (tests/sample_bake.cpp); nav::dynamic itself never links the baker.
#   tile_cut_test        cutTile on hand-made flat tiles with known answers: the overlap area of
#                        each footprint kind, convex CCW pieces, symmetric neighbours, portal
#                        lengths, one connected surface, detail coverage and edge flags, heights
#                        from the detail surface, height ranges and layers, the whole tile cut,
#                        determinism, merged pieces, limits, bad input, [dynamic][cut]
#   tile_cut_plaza_test  cutTile on the baked plaza: validation and prepareTile, paths round a box
#                        cut in one tile and across a tile border, nothing found inside it, 500
#                        seeded random footprints (and a second cut of each result),
#                        [dynamic][cut][plaza]
#   tile_cut_checks      what every test checks on a cut tile (cutTileProblem), footprint builders
#   obstacle_world_test   the ObstacleWorld on the baked plaza: paths round a box and a
#                         cylinder, a move, restoring the original tiles byte for byte, stale
#                         ids, bad input changing nothing, the update interval, memory,
#                         query threads while 8 obstacles move ([concurrency]), a path round a
#                         footprint on a tile corner (the funnel's near-apex side), the crossing
#                         test itself (XZ and the height along the segment), [dynamic][obstacles]
#   obstacle_levels_test  navbench obstacles' scenario on the generated levels and the five
#                         ../shared levels (skipped when absent): no path through an obstacle,
#                         no failed query, the original bytes back, [dynamic][obstacles][levels]
#   obstacle_crowd_test   crowd agents and obstacles: an agent goes round a box dropped on its
#                         way; on door_rooms one waits while a box fills the doorway and goes on
#                         when it is removed, [dynamic][crowd]
# obstacle_fixture.cpp bakes the obstacle tests' levels; their scenario is cli/navbench's own code.
nav_add_test(nav_tests_dynamic
  SOURCES
    tile_cut_checks.cpp
    tile_cut_test.cpp
    tile_cut_plaza_test.cpp
    obstacle_fixture.cpp
    obstacle_world_test.cpp
    obstacle_levels_test.cpp
    obstacle_crowd_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/sample_bake.cpp
    ${PROJECT_SOURCE_DIR}/cli/navbench/obstacle_scenario.cpp
    ${PROJECT_SOURCE_DIR}/cli/navbench/obstacle_run.cpp
  LIBS nav::dynamic nav::crowd nav::bake nav::format)
target_include_directories(nav_tests_dynamic PRIVATE ${PROJECT_SOURCE_DIR}/cli/navbench)

nav_check_test_sources()
