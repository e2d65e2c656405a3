# The runtime-only example (samples/runtime_example/main.cpp): links nav::runtime and nothing
# else; tests/runtime/CMakeLists.txt (the runtime link check) runs it and checks its link line.
add_executable(navbake_runtime_example main.cpp)
target_link_libraries(navbake_runtime_example PRIVATE nav::runtime)
nav_target_warnings(navbake_runtime_example)
