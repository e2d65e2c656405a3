# Tests of nav::runtime (tag [runtime]), in one executable. Hand-made tiles need nav::runtime
# only; the level tests bake samples/levels/courtyard.glb and the ../shared levels in memory with
# nav::bake (a test may link the baker; a game never does).
#   core_*           tile store, hot-swap snapshots (core_batch_swap_test: replaceTiles, one
#                    snapshot a batch), queries, [runtime][core]; core_alloc_test.cpp
#                    replaces the global operator new for this executable (it counts allocations
#                    while a window is open and passes every other one through)
#   geometry_test    point-query geometry: detail heights, nearest polygon against a brute force,
#                    straight-path end clamping, [runtime][geometry]
#   detail_ranges_test  the detail-triangle ranges surface lookups test first
#                    (runtime/src/poly_geometry.h): a lookup with them answers exactly as one
#                    without, [runtime][geometry][ranges]
#   nearest_layers_test  findNearestPoly over layered tiles and negative grid coordinates,
#                    [runtime][layers]
#   optimal_*_test   PathOptions::optimal, [runtime][optimal]: lengths equal an exact visibility
#                    graph's on hand-made grid levels with holes (grid) and on baked levels with
#                    random rotated prisms (baked); never longer than the default path on the
#                    plaza and the shared levels, measured against Detour's ([detour]); statuses
#   open_list_test   the A* open list (runtime/src/query_scratch.h): a short unsorted list that
#                    turns into a binary heap when it grows; pops come out least f first either
#                    way, [runtime][search][open]
#   poly_cost_test   the per-polygon cost overlay of A* (nav/runtime/poly_cost.h) and pathCost:
#                    an overlay on the direct route sends A* round the detour, analytic costs,
#                    null, empty and stale overlays change nothing, [runtime][poly_cost]
#   search_test      A* internals: the compact internal-neighbour links a tile gets when it is
#                    added, and the partial path's end polygon rule, [runtime][search]
#   islands_test     the islands of a snapshot (runtime/src/islands.h): the connected components
#                    findPath uses to end a partial path without searching the whole start
#                    island, [runtime][islands]
#   straight_path_corridor_test  findStraightPath trusts the corridor findPath just wrote and
#                    checks any other, [runtime][straight_path]
#   service_*        path modifiers and the query service, [runtime][service]; the swap stress
#                    test is also [concurrency] (scripts/sanitize.sh runs it under TSan). Meshes
#                    are built by hand in service_fixture.cpp; one smoothing test bakes
#                    samples/levels/courtyard.glb in memory
nav_add_test(nav_tests_runtime
  SOURCES
    area_state_test.cpp
    core_alloc_test.cpp
    core_bad_input_test.cpp
    core_level_test.cpp
    core_batch_swap_test.cpp
    core_mesh_test.cpp
    core_query_test.cpp
    geometry_test.cpp
    detail_ranges_test.cpp
    nearest_layers_test.cpp
    optimal_baked_test.cpp
    optimal_grid_test.cpp
    optimal_level_test.cpp
    open_list_test.cpp
    point_graph_test.cpp
    poly_cost_test.cpp
    search_test.cpp
    islands_test.cpp
    straight_path_corridor_test.cpp
    service_fixture.cpp
    ${PROJECT_SOURCE_DIR}/tests/sample_bake.cpp
    service_modifiers_test.cpp
    service_pool_test.cpp
    service_swap_stress_test.cpp
  LIBS nav::runtime nav::bake nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_runtime PRIVATE
  ${PROJECT_SOURCE_DIR}/runtime/src ${PROJECT_SOURCE_DIR}/samples/levelgen)

# The runtime link check: what a game links depends on nav::format (zstd) and threads only
# (docs/runtime.md), so samples/runtime_example links nav::runtime alone.
# 1. runtime.link_check.make_nav writes a hand-made .nav (no baker needed);
# 2. runtime.link_check.example runs the example on it and expects a found path;
# 3. runtime.link_check.dependencies checks with ldd that the example loads no Embree/assimp/
#    CLI11, and that nav_runtime's, nav_dynamic's and nav_format's CMake link libraries name none of
#    them.
if(TARGET navbake_runtime_example)
  add_executable(nav_link_check_make_nav link_check_make_nav.cpp service_fixture.cpp)
  target_link_libraries(nav_link_check_make_nav PRIVATE nav::runtime)
  nav_target_warnings(nav_link_check_make_nav)

  set(nav_link_check_nav ${CMAKE_CURRENT_BINARY_DIR}/link_check_grid.nav)
  add_test(NAME runtime.link_check.make_nav COMMAND nav_link_check_make_nav ${nav_link_check_nav})
  set_tests_properties(runtime.link_check.make_nav PROPERTIES FIXTURES_SETUP nav_link_check_nav)

  add_test(NAME runtime.link_check.example COMMAND navbake_runtime_example ${nav_link_check_nav})
  set_tests_properties(runtime.link_check.example PROPERTIES
    FIXTURES_REQUIRED nav_link_check_nav PASS_REGULAR_EXPRESSION "status ok, [0-9]+ points")

  set(nav_link_check_libs ${CMAKE_CURRENT_BINARY_DIR}/link_check_runtime_libs.txt)
  file(GENERATE OUTPUT ${nav_link_check_libs} CONTENT
    "nav_runtime: $<TARGET_PROPERTY:nav_runtime,LINK_LIBRARIES>\nnav_dynamic: $<TARGET_PROPERTY:nav_dynamic,LINK_LIBRARIES>\nnav_format: $<TARGET_PROPERTY:nav_format,LINK_LIBRARIES>\nexample: $<TARGET_PROPERTY:navbake_runtime_example,LINK_LIBRARIES>\n")
  add_test(NAME runtime.link_check.dependencies
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/link_check.sh $<TARGET_FILE:navbake_runtime_example> ${nav_link_check_libs})
endif()

nav_check_test_sources()
