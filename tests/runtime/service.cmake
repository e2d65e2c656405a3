# Path modifiers and the query service (tagged [runtime][service]; the swap stress test also
# [concurrency]). Meshes are built by hand in service_fixture.cpp; one smoothing test bakes
# samples/levels/courtyard.glb in memory, hence nav::bake (a test may link the baker).
nav_add_test(nav_tests_runtime_service
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/service_fixture.cpp
    ${CMAKE_CURRENT_LIST_DIR}/service_modifiers.cpp
    ${CMAKE_CURRENT_LIST_DIR}/service_pool.cpp
    ${CMAKE_CURRENT_LIST_DIR}/service_swap_stress.cpp
  LIBS nav::runtime nav::bake)
