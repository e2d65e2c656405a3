# libFuzzer targets for the two decoders of untrusted bytes, built when NAV_BUILD_FUZZERS=ON with
# clang (Debian: clang, libclang-rt-14-dev). scripts/sanitize.sh builds them under
# AddressSanitizer + UndefinedBehaviorSanitizer in build-fuzz/ and runs each for a bounded time;
# scripts/fuzz.sh runs them longer. docs/robustness.md (Fuzzing) says how.
#   fuzz_nav_file   parseNavFile + loadTile of every tile (container, checksums, zstd, tiles)
#   fuzz_tile       decodeTile on raw blob bytes (no checksum in the way)
#   fuzz_point_graph  PointGraph::fromJson (the runtime's JSON reader and the graph checks);
#                   seeds in graph_seeds/
#   nav_fuzz_corpus writes the seed corpus (hand-made tiles, seed_files.h)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NAV_BUILD_FUZZERS=ON needs clang's libFuzzer: configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (Debian: clang libclang-rt-14-dev)")
endif()

# Coverage feedback must reach into the decoder itself, not only the fuzz entry points.
target_compile_options(nav_format PRIVATE -fsanitize=fuzzer-no-link)

add_library(nav_fuzz_support STATIC seed_files.cpp decode_all.cpp reseal.cpp)
target_include_directories(nav_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nav_fuzz_support PUBLIC nav::format)
target_compile_options(nav_fuzz_support PRIVATE -fsanitize=fuzzer-no-link)
nav_target_warnings(nav_fuzz_support)

# nav_add_fuzzer(name source): a libFuzzer executable (libFuzzer supplies main()).
function(nav_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE nav_fuzz_support)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  nav_target_warnings(${name})
endfunction()

nav_add_fuzzer(fuzz_nav_file fuzz_nav_file.cpp)
nav_add_fuzzer(fuzz_tile fuzz_tile.cpp)
# The reader's own sources, compiled into the fuzzer with its coverage hooks (the rest of
# nav::runtime is not needed, and the fuzz tree's clang need not build all of it).
nav_add_fuzzer(fuzz_point_graph fuzz_point_graph.cpp)
target_sources(fuzz_point_graph PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src/json_value.cpp
                                        ${PROJECT_SOURCE_DIR}/runtime/src/point_graph.cpp
                                        ${PROJECT_SOURCE_DIR}/runtime/src/point_graph_json.cpp)
target_include_directories(fuzz_point_graph PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR}/runtime/src)

add_executable(nav_fuzz_corpus make_corpus.cpp)
target_link_libraries(nav_fuzz_corpus PRIVATE nav_fuzz_support)
# The support code carries coverage hooks; the fuzzer-no-link runtime defines them.
target_link_options(nav_fuzz_corpus PRIVATE -fsanitize=fuzzer-no-link)
nav_target_warnings(nav_fuzz_corpus)
