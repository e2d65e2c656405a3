# findStraightPath's trust of the corridor findPath just wrote (tag [runtime][q3]).
nav_add_test(nav_tests_runtime_q3_corridor
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/q3_corridor_tests.cpp
  LIBS nav::runtime)
