# A C program that takes the C API from an installed navbake: samples/c_example/main.c
# (NAV_C_EXAMPLE_SOURCE) built as C99 against find_package(navbake 0.1 COMPONENTS runtime) and
# nav::runtime_shared (libnavbake_runtime.so). A C-only project: no C++ compiler is enabled.
cmake_minimum_required(VERSION 3.22)
project(navbake_find_c LANGUAGES C)

find_package(navbake 0.1 REQUIRED COMPONENTS runtime)
if(NOT TARGET nav::runtime_shared)
  message(FATAL_ERROR "navbake: the runtime component did not define nav::runtime_shared")
endif()
get_target_property(nav_shared_type nav::runtime_shared TYPE)
if(NOT nav_shared_type STREQUAL "SHARED_LIBRARY")
  message(FATAL_ERROR "navbake: nav::runtime_shared is a ${nav_shared_type}, not a shared library")
endif()

add_executable(c_game ${NAV_C_EXAMPLE_SOURCE})
set_target_properties(c_game PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_game PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(c_game PRIVATE nav::runtime_shared)
