# Tests of nav::dynamic (tag [dynamic]), in one executable. The tile cut's tests bake
# samples/levels/plaza.glb in memory with nav::bake (a test may link the baker; nav::dynamic
# itself never does).
#   tile_cut_test        cutTile on hand-made flat tiles with known answers: areas, convexity,
#                        codes, heights, bad input, [dynamic][cut]
#   tile_cut_plaza_test  cutTile on the baked plaza: validation, prepareTile, paths round a cut
#                        box, 500 random footprints, [dynamic][cut][plaza]
nav_add_test(nav_tests_dynamic
  SOURCES
    tile_cut_checks.cpp
    tile_cut_test.cpp
    tile_cut_plaza_test.cpp
    ${PROJECT_SOURCE_DIR}/tests/sample_bake.cpp
  LIBS nav::dynamic nav::bake nav::format)

nav_check_test_sources()
