# nav_tests_cli_inspect: runs the built navinspect (info, diff, export) on .nav files the tests
# write from hand-made tiles, and loads its exports with assimp.
nav_add_test(nav_tests_cli_inspect
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/inspect_support.cpp
    ${CMAKE_CURRENT_LIST_DIR}/inspect_info_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/inspect_diff_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/inspect_export_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/inspect_baked_test.cpp
  LIBS nav_test_tiles nlohmann_json::nlohmann_json assimp::assimp)
if(TARGET navinspect)
  add_dependencies(nav_tests_cli_inspect navinspect)
endif()
