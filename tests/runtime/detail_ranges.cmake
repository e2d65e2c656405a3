# The detail-triangle ranges surface lookups test first (runtime/src/poly_geometry.h, tag
# [runtime][geometry][ranges]): a lookup with them must answer exactly as one without.
nav_add_test(nav_tests_runtime_detail_ranges
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/detail_ranges_tests.cpp
  LIBS nav::runtime)
target_include_directories(nav_tests_runtime_detail_ranges PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
