# End-to-end bake tests (tag [bake][e2e]): the analytic must-holds on samples/levels/courtyard.glb,
# determinism, incremental bakes, quality against Recast on ../shared (skipped when absent) and a
# hidden [.memory] measurement. Judged by an independent navmesh reader (e2e_navmesh_probe).
nav_add_test(nav_tests_bake_e2e
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/e2e_navmesh_probe.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_support.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_probe.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_courtyard.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_determinism.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_concurrent_bakes.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_incremental.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_recast_quality.cpp
    ${CMAKE_CURRENT_LIST_DIR}/e2e_memory.cpp
  LIBS nav::bake nav::format nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_bake_e2e PRIVATE ${PROJECT_SOURCE_DIR}/samples/levelgen)
