# nav::runtime: what a game links. Depends on nav::format (zstd) and threads only; no Embree,
# no assimp, no CLI11, no JSON library. tests/runtime/link_check proves it.
add_library(nav_runtime STATIC
  src/area_changes.cpp
  src/bezier.cpp
  src/find_path.cpp
  src/find_path_optimal.cpp
  src/islands.cpp
  src/json_value.cpp
  src/mesh_access.cpp
  src/nav_mesh.cpp
  src/nav_mesh_load.cpp
  src/nav_query.cpp
  src/optimal_search.cpp
  src/path_modifiers.cpp
  src/path_request.cpp
  src/point_graph.cpp
  src/point_graph_json.cpp
  src/poly_cost.cpp
  src/poly_geometry.cpp
  src/query_service.cpp
  src/query_scratch.cpp
  src/random_point.cpp
  src/raycast.cpp
  src/snapshot.cpp
  src/snapshot_builder.cpp
  src/status.cpp
  src/straight_path.cpp
  src/tile_links.cpp
  src/version.cpp
)
add_library(nav::runtime ALIAS nav_runtime)
set_target_properties(nav_runtime PROPERTIES EXPORT_NAME runtime)  # installed as nav::runtime too
target_include_directories(nav_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(nav_runtime PUBLIC nav::format Threads::Threads)
target_compile_definitions(nav_runtime PRIVATE NAV_VERSION_STRING="${PROJECT_VERSION}")
nav_target_warnings(nav_runtime)

# nav::crowd (runtime/crowd): agents and local avoidance on top of the runtime.
add_subdirectory(crowd)
# nav::dynamic (runtime/dynamic): runtime obstacles cut out of the tiles.
add_subdirectory(dynamic)

# libnavbake_runtime.so (runtime/c_api): the C API and the shared runtime library.
add_subdirectory(c_api)
