# The process setup of nav/bake/process_memory.h (tag [bake][process]): the allocator policy and
# the warm-up bake. Its own executable: the policy changes the process's malloc (ctest runs each
# case in a process of its own anyway).
nav_add_test(nav_tests_bake_process_memory
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/process_memory.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_support.cpp
  LIBS nav::bake nav::format)
