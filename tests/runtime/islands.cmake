# The islands of a snapshot (runtime/src/islands.h, tag [runtime][islands]): the connected
# components findPath uses to end a partial path without searching the whole start island.
nav_add_test(nav_tests_runtime_islands
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/islands_tests.cpp
  LIBS nav::runtime)
target_include_directories(nav_tests_runtime_islands PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
