# Sample programs and the sample-level generator. samples/levels/*.glb are committed outputs of
# navbake_levelgen (regenerate: see docs/samples.md).

if(NOT TARGET nlohmann_json::nlohmann_json)  # found already unless bake, tools and tests are all off
  nav_require(nlohmann_json nlohmann-json3-dev)
endif()

# The level generator as a library (the tests rebuild the levels from it) and its command line.
add_library(nav_levelgen STATIC
  levelgen/courtyard.cpp
  levelgen/door_rooms.cpp
  levelgen/gltf_writer.cpp
  levelgen/maze.cpp
  levelgen/mesh.cpp
  levelgen/plaza.cpp
  levelgen/terrain.cpp
)
target_include_directories(nav_levelgen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/levelgen)
target_link_libraries(nav_levelgen PUBLIC nav::format PRIVATE nlohmann_json::nlohmann_json)
nav_target_warnings(nav_levelgen)

add_executable(navbake_levelgen levelgen/main.cpp)
target_link_libraries(navbake_levelgen PRIVATE nav_levelgen)
nav_target_warnings(navbake_levelgen)

# The runtime-only example a game programmer copies first (links nav::runtime alone).
add_subdirectory(runtime_example)

# The C API example (links the shared runtime library, libnavbake_runtime.so).
add_subdirectory(c_example)
