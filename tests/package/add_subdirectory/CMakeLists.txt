# A game that builds navbake from source (NAV_SOURCE_DIR) with add_subdirectory, runtime only,
# and writes the same target names as a find_package user.
cmake_minimum_required(VERSION 3.22)
project(navbake_add_subdirectory LANGUAGES C CXX)

set(NAV_BUILD_BAKE OFF CACHE BOOL "")
add_subdirectory(${NAV_SOURCE_DIR} navbake)

# navbake as a subproject leaves the game's choices alone: no build type forced, no tests,
# tools or samples of its own.
if(CMAKE_BUILD_TYPE)
  message(FATAL_ERROR "navbake: add_subdirectory changed CMAKE_BUILD_TYPE to '${CMAKE_BUILD_TYPE}'")
endif()
foreach(target nav::runtime nav::format)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "navbake: add_subdirectory defined no ${target}")
  endif()
endforeach()
foreach(target nav_test_main navbake navbake_runtime_example)
  if(TARGET ${target})
    message(FATAL_ERROR "navbake: add_subdirectory built ${target}, the top-level project's")
  endif()
endforeach()

add_executable(game ${NAV_EXAMPLE_SOURCE})
target_link_libraries(game PRIVATE nav::runtime)
