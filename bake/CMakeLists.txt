# nav::bake: import (assimp), Embree voxelization, the Recast-class pipeline, tile assembly.
# assimp and Embree are PRIVATE: nothing above bake sees them.

# Raster half: import .. watershed regions.
set(NAV_BAKE_RASTER_SOURCES
  src/import.cpp
  src/raster_level.cpp
  src/voxelize.cpp
  src/solid_raster.cpp
  src/span_filters.cpp
  src/compact_build.cpp
  src/erode_areas.cpp
  src/mark_doors.cpp
  src/door_volumes.cpp
  src/distance_field.cpp
  src/watershed.cpp
  src/waypoint_graph.cpp
)
# Mesh half: contours .. tile blobs, the tile pipeline and the tiled parallel bake.
set(NAV_BAKE_MESH_SOURCES
  src/contours.cpp
  src/poly_mesh.cpp
  src/detail_mesh.cpp
  src/tile_assembly.cpp
  src/tile_pipeline.cpp
  src/tiled_bake.cpp
)

add_library(nav_bake STATIC
  src/version.cpp
  src/worker_pool.cpp
  src/process_memory.cpp
  ${NAV_BAKE_RASTER_SOURCES}
  ${NAV_BAKE_MESH_SOURCES}
)
add_library(nav::bake ALIAS nav_bake)
set_target_properties(nav_bake PROPERTIES EXPORT_NAME bake)  # installed as nav::bake too
target_include_directories(nav_bake
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(nav_bake
  PUBLIC nav::format
  PRIVATE assimp::assimp embree Threads::Threads
  # Header-only, used in src/import.cpp only: the installed nav::bake needs no Eigen.
  PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
target_compile_definitions(nav_bake PRIVATE NAV_VERSION_STRING="${PROJECT_VERSION}")
nav_target_warnings(nav_bake)
