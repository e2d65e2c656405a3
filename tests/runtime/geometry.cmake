# Point-query geometry (tag [runtime][geometry]): detail heights, nearest polygon against a brute
# force, straight-path end clamping. Hand-made tiles, nav::runtime only.
nav_add_test(nav_tests_runtime_geometry
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/geometry_tests.cpp
  LIBS nav::runtime)
