# navbake on hostile input (issue 6, tag [cli][robustness]): assimp's broken glTF files, empty,
# random and truncated files, NaN and degenerate triangles, a partly usable level, SIGKILL at
# random moments over an existing .nav, and a level too large for its cell size. Runs the built
# tool (<build>/cli/navbake) and reuses navbake_run.cpp (the navbake CLI tests' runner) and the
# fuzzers' hand-made .nav (tests/fuzz) as the "existing good output".
nav_add_test(nav_tests_cli_robustness
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/robustness_process.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robustness_support.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robustness_assimp.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robustness_inputs.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robustness_crash.cpp
    ${CMAKE_CURRENT_LIST_DIR}/robustness_limits.cpp
    ${CMAKE_CURRENT_LIST_DIR}/navbake_run.cpp
    ${PROJECT_SOURCE_DIR}/tests/fuzz/seed_files.cpp
    ${PROJECT_SOURCE_DIR}/tests/fuzz/decode_all.cpp
  LIBS nav::format nlohmann_json::nlohmann_json)
target_include_directories(nav_tests_cli_robustness PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
if(TARGET navbake)
  add_dependencies(nav_tests_cli_robustness navbake)
endif()
