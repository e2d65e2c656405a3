# Corrupt, truncated and oversized .nav files and tile blobs are rejected; killed writers never
# damage a file (issue 6). The hand-made seed files and the decode path come from tests/fuzz, so
# the fuzzers and these tests exercise exactly the same code.
nav_add_test(nav_tests_format_corruption
  SOURCES
    corruption_support.cpp
    corruption_truncation.cpp
    corruption_flips.cpp
    corruption_limits.cpp
    corruption_atomic_write.cpp
    corruption_replay.cpp
    alloc_probe.cpp
    ${PROJECT_SOURCE_DIR}/tests/fuzz/seed_files.cpp
    ${PROJECT_SOURCE_DIR}/tests/fuzz/decode_all.cpp
    ${PROJECT_SOURCE_DIR}/tests/fuzz/reseal.cpp
  LIBS nav::format)
target_include_directories(nav_tests_format_corruption PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
