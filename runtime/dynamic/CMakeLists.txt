# nav::dynamic: runtime obstacles on top of the runtime (docs/dynamic.md): cutting obstacle
# footprints out of a tile's polygons (tile_cut*.cpp, cut_*.cpp) and the ObstacleWorld that
# keeps each tile's original, recuts it with every obstacle over it and publishes an update's
# tiles as one snapshot (obstacle_world.cpp, obstacle_shape.cpp). Depends on nav::runtime only;
# no bake dependency (tests/runtime/link_check.sh checks its link line).
add_library(nav_dynamic STATIC
  src/cut_clip.cpp
  src/cut_detail.cpp
  src/cut_links.cpp
  src/cut_merge.cpp
  src/cut_split.cpp
  src/cut_weld.cpp
  src/obstacle_shape.cpp
  src/obstacle_world.cpp
  src/tile_cut.cpp
  src/tile_cut_assemble.cpp
  src/tile_cut_input.cpp
)
add_library(nav::dynamic ALIAS nav_dynamic)
set_target_properties(nav_dynamic PROPERTIES EXPORT_NAME dynamic)
target_include_directories(nav_dynamic PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(nav_dynamic PUBLIC nav::runtime)
nav_target_warnings(nav_dynamic)
