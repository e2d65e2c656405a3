# nav_tests_format: tile codec, container codec, golden v1 file, corruption, atomic writes.
add_library(nav_test_tiles STATIC ${CMAKE_CURRENT_LIST_DIR}/test_tiles.cpp)
target_include_directories(nav_test_tiles PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(nav_test_tiles PUBLIC nav::format)
nav_target_warnings(nav_test_tiles)

nav_add_test(nav_tests_format
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/alloc_probe.cpp
    ${CMAKE_CURRENT_LIST_DIR}/tile_codec_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/container_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/golden_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/file_io_test.cpp
  LIBS nav_test_tiles ${NAV_ZSTD_TARGET})  # zstd: the frame test compares with ZSTD_compress

# Regenerates tests/format/golden/v1.nav (see make_golden.cpp; never part of the test run).
add_executable(nav_make_golden_v1 ${CMAKE_CURRENT_LIST_DIR}/make_golden.cpp)
target_link_libraries(nav_make_golden_v1 PRIVATE nav_test_tiles)
nav_target_warnings(nav_make_golden_v1)
