# Runtime core: tile store, hot-swap snapshots, queries (tag [runtime][core]).
nav_add_test(nav_tests_runtime_core
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/core_bad_input_tests.cpp
    ${CMAKE_CURRENT_LIST_DIR}/core_mesh_tests.cpp
    ${CMAKE_CURRENT_LIST_DIR}/core_query_tests.cpp
  LIBS nav::runtime)
