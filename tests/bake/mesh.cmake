# Mesh half of the bake (contours .. tile blobs, tile pipeline, tiled parallel bake), tagged
# [bake][mesh]. Heightfields are built directly by the tests (mesh_support), so these tests do not
# depend on the raster half except for the bakeLevel() ones.
nav_add_test(nav_tests_bake_mesh
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/mesh_support.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mesh_contours.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mesh_polygons.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mesh_detail.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mesh_tiled_bake.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mesh_shared_levels.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mesh_accuracy.cpp
  LIBS nav::bake nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_bake_mesh PRIVATE ${PROJECT_SOURCE_DIR}/bake/src ${CMAKE_CURRENT_LIST_DIR})
