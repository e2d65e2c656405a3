# The runtime link check (issue 2, 4): samples/runtime_example links nav::runtime alone.
# 1. runtime.link_check.make_nav writes a hand-made .nav (no baker needed);
# 2. runtime.link_check.example runs the example on it and expects a found path;
# 3. runtime.link_check.dependencies checks with ldd that the example loads no Embree/assimp/
#    CLI11, and that nav_runtime's and nav_format's CMake link libraries name none of them.
if(TARGET navbake_runtime_example)
  add_executable(nav_link_check_make_nav
    ${CMAKE_CURRENT_LIST_DIR}/link_check_make_nav.cpp
    ${CMAKE_CURRENT_LIST_DIR}/service_fixture.cpp)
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
    "nav_runtime: $<TARGET_PROPERTY:nav_runtime,LINK_LIBRARIES>\nnav_format: $<TARGET_PROPERTY:nav_format,LINK_LIBRARIES>\nexample: $<TARGET_PROPERTY:navbake_runtime_example,LINK_LIBRARIES>\n")
  add_test(NAME runtime.link_check.dependencies
    COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/link_check.sh $<TARGET_FILE:navbake_runtime_example> ${nav_link_check_libs})
endif()
