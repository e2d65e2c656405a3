# nav::runtime: what a game links. Depends on nav::format (zstd) and threads only; no Embree,
# no assimp, no CLI11, no JSON library. tests/runtime/link_check proves it.
add_library(nav_runtime STATIC
  src/status.cpp
  src/version.cpp
)
add_library(nav::runtime ALIAS nav_runtime)
target_include_directories(nav_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(nav_runtime PUBLIC nav::format Threads::Threads)
target_compile_definitions(nav_runtime PRIVATE NAV_VERSION_STRING="${PROJECT_VERSION}")
nav_target_warnings(nav_runtime)
