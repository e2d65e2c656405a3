# nav_tests_cli_query (tag [cli][query]): runs the built `navinspect query`, `navbench query` and
# `navbench hotswap` on .nav files written from the hand-made grid levels of tests/runtime.
nav_add_test(nav_tests_cli_query
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/query_tools_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/inspect_support.cpp
    ${PROJECT_SOURCE_DIR}/tests/runtime/service_fixture.cpp
  LIBS nav_test_tiles nav::runtime nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_cli_query PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
foreach(tool navinspect navbench)
  if(TARGET ${tool})
    add_dependencies(nav_tests_cli_query ${tool})
  endif()
endforeach()
