# Catch2 2.13 tests, every TEST_CASE registered with ctest: one executable per module, and a second
# one where tests cannot share it (tests/<module>/CMakeLists.txt lists the sources and says why).
include(Catch)

# Where tests find data: this repository's samples, and ../shared beside the clone (optional:
# tests that need it skip with a message when it is absent).
set(NAV_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared levels and Recast reference")

add_library(nav_test_main STATIC catch_main.cpp test_paths.cpp)
target_include_directories(nav_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nav_test_main PUBLIC Catch2::Catch2 nav::format)
target_compile_definitions(nav_test_main PRIVATE
  NAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NAV_SHARED_DIR="${NAV_SHARED_DIR}"
  NAV_BINARY_DIR="${PROJECT_BINARY_DIR}")

# nav_add_test(name SOURCES... [LIBS ...]): a Catch2 executable whose test cases ctest lists.
function(nav_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE nav_test_main ${ARG_LIBS})
  nav_target_warnings(${name})
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES TIMEOUT 600)
endfunction()

# nav_check_test_sources([SKIPPED regex]): at the end of a module's CMakeLists.txt, stops the
# configure when a *_test.cpp of the folder is in no target (its tests would never run) or a
# *.cmake file lies there (nothing includes it: list its sources in CMakeLists.txt instead).
# SKIPPED: the files a configuration leaves out on purpose (e.g. when the samples are not built).
function(nav_check_test_sources)
  cmake_parse_arguments(ARG "" "SKIPPED" "" ${ARGN})
  file(GLOB tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  file(GLOB fragments CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
  if(fragments)
    message(FATAL_ERROR "${CMAKE_CURRENT_SOURCE_DIR}: ${fragments} is included by nothing: "
                        "list its sources in this folder's CMakeLists.txt")
  endif()
  set(listed "")
  get_directory_property(targets BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(sources ${target} SOURCES)
    if(sources)
      list(APPEND listed ${sources})
    endif()
  endforeach()
  foreach(test IN LISTS tests)
    if(NOT test IN_LIST listed AND NOT (ARG_SKIPPED AND test MATCHES "${ARG_SKIPPED}"))
      message(FATAL_ERROR "${CMAKE_CURRENT_SOURCE_DIR}/${test} is in no test executable: add it to one "
                          "in this folder's CMakeLists.txt")
    endif()
  endforeach()
endfunction()

add_subdirectory(format)
add_subdirectory(bake)
add_subdirectory(runtime)
add_subdirectory(crowd)
add_subdirectory(dynamic)
add_subdirectory(c_api)
add_subdirectory(cli)
add_subdirectory(package)
