# Sample-level generator tests (tag [bake][samples]): the committed .glb files are what
# navbake_levelgen writes, assimp reads them as navbake will, and every point of
# samples/levelgen/courtyard_layout.h lies on the geometry it names.
if(TARGET nav_levelgen)
  nav_add_test(nav_tests_levelgen
    SOURCES
      ${CMAKE_CURRENT_LIST_DIR}/levelgen_support.cpp
      ${CMAKE_CURRENT_LIST_DIR}/levelgen_files.cpp
      ${CMAKE_CURRENT_LIST_DIR}/levelgen_assimp.cpp
      ${CMAKE_CURRENT_LIST_DIR}/levelgen_layout.cpp
    LIBS nav_levelgen assimp::assimp)
  target_compile_definitions(nav_tests_levelgen PRIVATE NAV_LEVELGEN_EXE="$<TARGET_FILE:navbake_levelgen>")
  add_dependencies(nav_tests_levelgen navbake_levelgen)
endif()
