# What find_package(navbake) answers to each kind of request, configure only. Run against a
# full prefix and against one installed with --component runtime (NAV_BAKE_INSTALLED OFF).
cmake_minimum_required(VERSION 3.22)
project(navbake_find_errors LANGUAGES CXX)

# expect(CONDITION... MESSAGE text): stops configure with `text` unless CONDITION holds.
macro(expect)
  cmake_parse_arguments(EXPECT "" "MESSAGE" "" ${ARGN})
  if(NOT (${EXPECT_UNPARSED_ARGUMENTS}))
    message(FATAL_ERROR "navbake package: ${EXPECT_MESSAGE}")
  endif()
  message(STATUS "ok: ${EXPECT_MESSAGE}")
endmacro()

# A bare request loads the runtime and looks for nothing of the baker.
find_package(navbake 0.1 QUIET)
expect(navbake_FOUND AND TARGET nav::runtime AND TARGET nav::format
       MESSAGE "find_package(navbake 0.1) defines nav::runtime and nav::format")
expect(NOT TARGET nav::bake MESSAGE "find_package(navbake) loads no nav::bake")
foreach(package assimp embree Eigen3 nlohmann_json)
  expect(NOT DEFINED ${package}_DIR MESSAGE "find_package(navbake) looks for no ${package}")
endforeach()

# Versions: SameMajorVersion.
find_package(navbake 0.0.1 QUIET)
expect(navbake_FOUND MESSAGE "0.1 meets a request for 0.0.1")
find_package(navbake 1.0 QUIET)
expect(NOT navbake_FOUND MESSAGE "0.1 does not meet a request for 1.0")
find_package(navbake 0.2 QUIET)
expect(NOT navbake_FOUND MESSAGE "0.1 does not meet a request for 0.2")

# Unknown components.
find_package(navbake 0.1 QUIET COMPONENTS runtime warp_drive)
expect(NOT navbake_FOUND AND NOT navbake_warp_drive_FOUND
       MESSAGE "an unknown required component fails find_package")
expect(navbake_NOT_FOUND_MESSAGE MATCHES "unknown component 'warp_drive'"
       MESSAGE "the failure names the unknown component")
find_package(navbake 0.1 QUIET COMPONENTS runtime OPTIONAL_COMPONENTS warp_drive)
expect(navbake_FOUND AND NOT navbake_warp_drive_FOUND
       MESSAGE "an unknown optional component leaves navbake found")

# The bake component, installed or not.
find_package(navbake 0.1 QUIET COMPONENTS runtime OPTIONAL_COMPONENTS bake)
expect(navbake_FOUND AND navbake_runtime_FOUND MESSAGE "an optional bake leaves navbake found")
if(NAV_BAKE_INSTALLED)
  expect(navbake_bake_FOUND AND TARGET nav::bake MESSAGE "an installed bake component is found")
else()
  expect(NOT navbake_bake_FOUND AND NOT TARGET nav::bake
         MESSAGE "a bake component not installed is not found")
  find_package(navbake 0.1 QUIET COMPONENTS bake)
  expect(NOT navbake_FOUND MESSAGE "a required bake component not installed fails find_package")
  expect(navbake_NOT_FOUND_MESSAGE MATCHES "the bake component is not installed"
         MESSAGE "the failure says the bake component is not installed")
endif()
