# Tests of nav::bake (tag [bake]), in one executable but for process_memory and concurrent bakes
# (below):
#   raster_*    the raster half (import .. watershed regions), [bake][raster]
#   mesh_*      the mesh half (contours .. tile blobs, tile pipeline, tiled parallel bake),
#               [bake][mesh]; heightfields are built directly by the tests (mesh_support)
#   schedule_*  level-wide bake work and tile scheduling: the triangle-count bound that orders the
#               tiles, the scene built on several threads, the critical-path figures of
#               bakeLevel() and the WorkerPool the bake's steps share, [bake][schedule]
#   e2e_*       end to end: the analytic must-holds on samples/levels/courtyard.glb and plaza.glb,
#               determinism, incremental bakes, quality against Recast on ../shared (skipped when
#               absent) and a hidden [.memory] measurement, [bake][e2e]; judged by an independent
#               navmesh reader (e2e_navmesh_probe)
#   levelgen_*  the sample levels (when the samples are built), [bake][samples]: the committed
#               .glb files are what navbake_levelgen writes, assimp reads them as navbake will,
#               every point of samples/levelgen/courtyard_layout.h lies on the geometry it names
#               and plaza.glb holds the sizes of plaza_layout.h
nav_add_test(nav_tests_bake
  SOURCES
    raster_scenes_test.cpp
    raster_filters_test.cpp
    raster_solid_test.cpp
    raster_ray_samples_test.cpp
    raster_import_test.cpp
    raster_level_input_test.cpp
    raster_courtyard_test.cpp
    raster_shared_levels_test.cpp
    mesh_support.cpp
    mesh_contours_test.cpp
    mesh_polygons_test.cpp
    mesh_detail_test.cpp
    mesh_tiled_bake_test.cpp
    mesh_shared_levels_test.cpp
    mesh_accuracy_test.cpp
    schedule_test.cpp
    schedule_worker_pool_test.cpp
    e2e_navmesh_probe.cpp
    e2e_support.cpp
    e2e_probe_test.cpp
    e2e_courtyard_test.cpp
    e2e_plaza_test.cpp
    e2e_determinism_test.cpp
    e2e_incremental_test.cpp
    e2e_recast_quality_test.cpp
    e2e_memory_test.cpp
  LIBS nav::bake nav::format nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_bake PRIVATE
  ${PROJECT_SOURCE_DIR}/bake/src ${PROJECT_SOURCE_DIR}/samples/levelgen ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET nav_levelgen)
  target_sources(nav_tests_bake PRIVATE
    levelgen_support.cpp
    levelgen_files_test.cpp
    levelgen_assimp_test.cpp
    levelgen_layout_test.cpp
    levelgen_plaza_test.cpp)
  target_link_libraries(nav_tests_bake PRIVATE nav_levelgen assimp::assimp)
  target_compile_definitions(nav_tests_bake PRIVATE NAV_LEVELGEN_EXE="$<TARGET_FILE:navbake_levelgen>")
  add_dependencies(nav_tests_bake navbake_levelgen)
endif()

# Overlapping bakes in one process give the bytes of a lone bake (tag [bake][e2e][concurrency];
# docs/robustness.md, Embree and ThreadSanitizer). Its own executable so that the TSan step of
# scripts/sanitize.sh, which builds every executable holding [concurrency] tests, builds this
# one file rather than all the bake tests.
nav_add_test(nav_tests_bake_concurrency
  SOURCES e2e_concurrent_bakes_test.cpp e2e_support.cpp
  LIBS nav::bake nav::format)

# The process setup of nav/bake/process_memory.h (tag [bake][process]): the allocator policy and
# the warm-up bake, counted in page faults. Its own executable: the policy changes the process's
# malloc, and other tests' allocations would blur the page-fault counts.
nav_add_test(nav_tests_bake_process_memory
  SOURCES process_memory_test.cpp e2e_support.cpp
  LIBS nav::bake nav::format)

# Door volumes (tag [bake][doors]; docs/baking.md, "Doors"): the analytic corridor scene, and
# with the samples door_rooms.glb, glTF extras and navbake's errors and warnings. Its own
# executable, as it reads the bakes back through nav::runtime (paths with and without the door).
nav_add_test(nav_tests_bake_doors
  SOURCES doors_scene_test.cpp doors_support.cpp e2e_support.cpp
  LIBS nav::bake nav::runtime nav::format nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_bake_doors PRIVATE ${PROJECT_SOURCE_DIR}/bake/src ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET nav_levelgen)
  target_sources(nav_tests_bake_doors PRIVATE doors_level_test.cpp levelgen_support.cpp waypoints_test.cpp)
  target_link_libraries(nav_tests_bake_doors PRIVATE nav_levelgen assimp::assimp)
endif()
if(TARGET navbake)
  add_dependencies(nav_tests_bake_doors navbake)
endif()

# Waypoint nodes (waypoints_test, [bake][waypoints]) ride in the same executable: their scene
# comes from the level generator and their graph is read back by nav::runtime.
# Without the samples (NAV_BUILD_SAMPLES=OFF) the levelgen, door-level and waypoint tests are left out.
nav_check_test_sources(SKIPPED "^(levelgen_|doors_level_|waypoints_)")
