# nav::dynamic: runtime changes to a baked NavMesh: obstacles cut into tiles (ObstacleWorld,
# docs/dynamic.md). Depends on nav::runtime only; no bake dependency.
add_library(nav_dynamic STATIC
  src/obstacle_shape.cpp
  src/obstacle_world.cpp
  src/tile_cut_provisional.cpp
)
add_library(nav::dynamic ALIAS nav_dynamic)
set_target_properties(nav_dynamic PROPERTIES EXPORT_NAME dynamic)
target_include_directories(nav_dynamic PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(nav_dynamic PUBLIC nav::runtime)
nav_target_warnings(nav_dynamic)
