# A game that takes the runtime from an installed navbake: samples/runtime_example/main.cpp
# (NAV_EXAMPLE_SOURCE) built against find_package(navbake 0.1 COMPONENTS runtime).
cmake_minimum_required(VERSION 3.22)
project(navbake_find_runtime LANGUAGES CXX)

find_package(navbake 0.1 REQUIRED COMPONENTS runtime)
if(NOT navbake_runtime_FOUND OR NOT TARGET nav::runtime OR NOT TARGET nav::format)
  message(FATAL_ERROR "navbake: the runtime component did not define nav::runtime and nav::format")
endif()
if(TARGET nav::bake)
  message(FATAL_ERROR "navbake: COMPONENTS runtime loaded nav::bake")
endif()

add_executable(game ${NAV_EXAMPLE_SOURCE})
target_link_libraries(game PRIVATE nav::runtime)
