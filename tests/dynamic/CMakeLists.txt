# Tests of nav::dynamic (tag [dynamic]), in one executable. It links nav::bake to bake the plaza
# sample in memory (tests/sample_bake.cpp); nav::dynamic itself never links the baker.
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
nav_add_test(nav_tests_dynamic
  SOURCES
    tile_cut_checks.cpp
    tile_cut_test.cpp
    tile_cut_plaza_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/sample_bake.cpp
  LIBS nav::dynamic nav::bake nav::format)

nav_check_test_sources()
