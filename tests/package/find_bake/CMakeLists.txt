# A tool that takes the baker from an installed navbake: bake_consumer.cpp built against
# find_package(navbake 0.1 COMPONENTS bake).
cmake_minimum_required(VERSION 3.22)
project(navbake_find_bake LANGUAGES CXX)

find_package(navbake 0.1 REQUIRED COMPONENTS bake)
if(NOT navbake_bake_FOUND OR NOT TARGET nav::bake)
  message(FATAL_ERROR "navbake: the bake component did not define nav::bake")
endif()

add_executable(bake_consumer bake_consumer.cpp)
target_link_libraries(bake_consumer PRIVATE nav::bake)
