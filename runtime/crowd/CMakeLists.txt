# nav::crowd: agents on the navmesh (Crowd: paths, steering, movement on the surface) and the
# local-avoidance solver they use (ORCA-class reciprocal velocity obstacles, docs/crowd.md). Depends on nav::runtime only; no bake dependency.
add_library(nav_crowd STATIC
  src/agent_grid.cpp
  src/agent_params.cpp
  src/avoidance.cpp
  src/boundary.cpp
  src/crowd.cpp
  src/crowd_arrival.cpp
  src/crowd_doors.cpp
  src/crowd_metrics.cpp
  src/crowd_paths.cpp
  src/crowd_routes.cpp
  src/crowd_update.cpp
  src/density_field.cpp
  src/density_repath.cpp
  src/half_planes.cpp
  src/linear_program.cpp
  src/separation.cpp
  src/steering.cpp
  src/surface_move.cpp
  src/task_pool.cpp
)
add_library(nav::crowd ALIAS nav_crowd)
set_target_properties(nav_crowd PROPERTIES EXPORT_NAME crowd)
target_include_directories(nav_crowd PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(nav_crowd PUBLIC nav::runtime)
nav_target_warnings(nav_crowd)
