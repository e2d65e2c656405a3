# findNearestPoly over layered tiles and negative grid coordinates (tag [runtime][q4b]).
nav_add_test(nav_tests_runtime_q4b_nearest
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/q4b_nearest_tests.cpp
  LIBS nav::runtime)
