# Runtime core: tile store, hot-swap snapshots, queries (tag [runtime][core]).
# Hand-made tiles need nav::runtime only; the level tests bake samples/levels/courtyard.glb and
# the ../shared levels in memory with nav::bake (a test may link the baker; a game never does).
nav_add_test(nav_tests_runtime_core
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/core_alloc_tests.cpp
    ${CMAKE_CURRENT_LIST_DIR}/core_bad_input_tests.cpp
    ${CMAKE_CURRENT_LIST_DIR}/core_level_tests.cpp
    ${CMAKE_CURRENT_LIST_DIR}/core_mesh_tests.cpp
    ${CMAKE_CURRENT_LIST_DIR}/core_query_tests.cpp
  LIBS nav::runtime nav::bake nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_runtime_core PRIVATE ${PROJECT_SOURCE_DIR}/samples/levelgen ${PROJECT_SOURCE_DIR}/runtime/src)
