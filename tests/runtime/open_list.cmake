# The A* open list (runtime/src/query_scratch.h, tag [runtime][search][open]): a short unsorted
# list that turns into a binary heap when it grows; pops must come out least f first either way.
nav_add_test(nav_tests_runtime_open_list
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/open_list_tests.cpp
  LIBS nav::runtime)
target_include_directories(nav_tests_runtime_open_list PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
