# nav::format: the .nav container and tile blob codec. Depends on zstd only.
add_library(nav_format STATIC
  src/assert.cpp
  src/bake_config.cpp
  src/bv_tree.cpp
  src/config_fields.cpp
  src/container_codec.cpp
  src/file_io.cpp
  src/hash.cpp
  src/tile_codec.cpp
)
add_library(nav::format ALIAS nav_format)
set_target_properties(nav_format PROPERTIES EXPORT_NAME format)  # installed as nav::format too
target_include_directories(nav_format PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(nav_format PRIVATE ${NAV_ZSTD_TARGET})
target_compile_features(nav_format PUBLIC cxx_std_20)
nav_target_warnings(nav_format)
