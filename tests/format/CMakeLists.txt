# Tests of nav::format (tag [format]): tile codec, container codec, the golden v1 file, file I/O
# and atomic writes, and corrupt input (tag [format][corruption]): corrupt, truncated and oversized
# .nav files and tile blobs are rejected and killed writers never damage a file
# (docs/robustness.md). The corruption tests take the hand-made seed files and the decode path
# from tests/fuzz, so the fuzzers and these tests exercise exactly the same code.

# Hand-made tiles (test_tiles.h), shared with the CLI tests.
add_library(nav_test_tiles STATIC test_tiles.cpp)
target_include_directories(nav_test_tiles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nav_test_tiles PUBLIC nav::format)
nav_target_warnings(nav_test_tiles)

# The fuzzers' seed files, decode path and re-sealing (tests/fuzz), shared with the CLI tests.
set(nav_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
add_library(nav_test_seeds STATIC
  ${nav_fuzz_dir}/seed_files.cpp ${nav_fuzz_dir}/decode_all.cpp ${nav_fuzz_dir}/reseal.cpp)
target_include_directories(nav_test_seeds PUBLIC ${nav_fuzz_dir})
target_link_libraries(nav_test_seeds PUBLIC nav::format)
nav_target_warnings(nav_test_seeds)

# alloc_probe.cpp replaces the global operator new for this executable (it passes allocations
# through and records the largest while a probe is open).
nav_add_test(nav_tests_format
  SOURCES
    alloc_probe.cpp
    tile_codec_test.cpp
    container_test.cpp
    golden_test.cpp
    file_io_test.cpp
    corruption_support.cpp
    corruption_truncation_test.cpp
    corruption_flips_test.cpp
    corruption_limits_test.cpp
    corruption_atomic_write_test.cpp
    corruption_replay_test.cpp
  LIBS nav_test_tiles nav_test_seeds ${NAV_ZSTD_TARGET})  # zstd: the frame test compares with ZSTD_compress

# Regenerates tests/format/golden/v1.nav (see make_golden.cpp; never part of the test run).
add_executable(nav_make_golden_v1 make_golden.cpp)
target_link_libraries(nav_make_golden_v1 PRIVATE nav_test_tiles)
nav_target_warnings(nav_make_golden_v1)

nav_check_test_sources()
