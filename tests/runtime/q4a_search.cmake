# A* search internals of the third speed round (tag [runtime][q4a]): the compact internal-neighbour
# tables a tile gets when it is added, and the partial path's end polygon rule.
nav_add_test(nav_tests_runtime_q4a_search
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/q4a_search_tests.cpp
  LIBS nav::runtime)
target_include_directories(nav_tests_runtime_q4a_search PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
