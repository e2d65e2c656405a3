# Level-wide bake work and tile scheduling (tag [bake][schedule]): the triangle-count bound that
# orders the tiles, the scene built on several threads, the critical-path figures of bakeLevel(),
# and the WorkerPool the bake's steps share.
nav_add_test(nav_tests_bake_schedule
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/schedule_tests.cpp ${CMAKE_CURRENT_LIST_DIR}/schedule_worker_pool.cpp
  LIBS nav::bake)
target_include_directories(nav_tests_bake_schedule PRIVATE ${PROJECT_SOURCE_DIR}/bake/src)
