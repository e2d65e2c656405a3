# Raster half of the bake (import .. watershed regions), tagged [bake][raster].
nav_add_test(nav_tests_bake_raster
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/raster_scenes.cpp
    ${CMAKE_CURRENT_LIST_DIR}/raster_filters.cpp
    ${CMAKE_CURRENT_LIST_DIR}/raster_solid.cpp
    ${CMAKE_CURRENT_LIST_DIR}/raster_ray_samples.cpp
    ${CMAKE_CURRENT_LIST_DIR}/raster_import.cpp
    ${CMAKE_CURRENT_LIST_DIR}/raster_level_input.cpp
    ${CMAKE_CURRENT_LIST_DIR}/raster_courtyard.cpp
    ${CMAKE_CURRENT_LIST_DIR}/raster_shared_levels.cpp
  LIBS nav::bake)
target_include_directories(nav_tests_bake_raster PRIVATE
  ${PROJECT_SOURCE_DIR}/bake/src ${PROJECT_SOURCE_DIR}/samples/levelgen)
