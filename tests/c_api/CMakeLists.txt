# Tests of the C API and libnavbake_runtime.so (tag [c_api]), in one executable that links the
# shared library (the API under test) and, for baking samples and the equality tests, nav::bake
# and the static nav::runtime (the .so keeps its copy of the runtime local, so both coexist).
#   c_api_null_test        every function with NULL for each pointer argument
#   c_api_bytes_test       unreadable files, truncated and corrupt .nav bytes
#   c_api_path_test        nav_find_path: sizes, too-small buffers, NaN, options, hot swap
#   c_api_equality_test    the C API's paths equal runPathRequest's, [c_api][equality]
#   c_api_doors_test       doors and areas
#   c_api_crowd_test       the crowd: agents, ids, readers
#   c_api_concurrency_test two query threads while tiles are replaced, [concurrency] (TSan)
#   c_api_smoke_test       runs c_header_smoke.c: the header compiled as C99 -pedantic -Werror,
#                          every function called once
# Also here: the C sample on a baked plaza (c_api.sample.*) and the ABI check (c_api.abi).

# The C99 file in an object library of its own, with C flags only.
add_library(nav_c_header_smoke OBJECT c_header_smoke.c)
set_target_properties(nav_c_header_smoke PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(nav_c_header_smoke PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(nav_c_header_smoke PRIVATE ${PROJECT_SOURCE_DIR}/runtime/c_api/include)

nav_add_test(nav_tests_c_api
  SOURCES
    c_api_fixture.cpp
    c_api_null_test.cpp
    c_api_bytes_test.cpp
    c_api_path_test.cpp
    c_api_equality_test.cpp
    c_api_doors_test.cpp
    c_api_obstacles_test.cpp
    c_api_crowd_test.cpp
    c_api_concurrency_test.cpp
    c_api_smoke_test.cpp
    $<TARGET_OBJECTS:nav_c_header_smoke>
  LIBS nav::runtime_shared nav::runtime nav::bake nlohmann_json::nlohmann_json)

# The C sample finds a path across a plaza baked by the navbake CLI.
if(TARGET navbake_c_example AND TARGET navbake)
  set(nav_c_sample_nav ${CMAKE_CURRENT_BINARY_DIR}/plaza.nav)
  add_test(NAME c_api.sample.bake
    COMMAND navbake ${PROJECT_SOURCE_DIR}/samples/levels/plaza.glb -o ${nav_c_sample_nav})
  set_tests_properties(c_api.sample.bake PROPERTIES FIXTURES_SETUP nav_c_sample_nav)
  add_test(NAME c_api.sample.run COMMAND navbake_c_example ${nav_c_sample_nav})
  set_tests_properties(c_api.sample.run PROPERTIES FIXTURES_REQUIRED nav_c_sample_nav
    PASS_REGULAR_EXPRESSION "status ok, [0-9]+ points, [0-9.]+ m\n  -40.000 [0-9.]+ -40.000\n.*  40.000 [0-9.]+ 40.000\n$")
  add_test(NAME c_api.sample.missing_file COMMAND navbake_c_example ${CMAKE_CURRENT_BINARY_DIR}/missing.nav)
  set_tests_properties(c_api.sample.missing_file PROPERTIES WILL_FAIL ON)

  # The binding sketches of docs/c-api.md (bindings/), built and run on the same plaza where a
  # compiler for them is found: Rust with rustc, C# with mono's mcs (docs/c-api.md says what the
  # project's machines have). Sanitizer trees skip them (the library would need the runtime).
  set(nav_plaza_path_regex "status ok, [0-9]+ points, [0-9.]+ m\n  -40.000 [0-9.]+ -40.000\n.*  40.000 [0-9.]+ 40.000\n")
  set(nav_shared_dir $<TARGET_FILE_DIR:navbake_runtime_shared>)
  find_program(NAV_RUSTC rustc)
  if(NAV_RUSTC AND NOT NAV_SANITIZE)
    add_test(NAME c_api.bindings.rust.build
      COMMAND ${NAV_RUSTC} --edition 2021 ${CMAKE_CURRENT_SOURCE_DIR}/bindings/navbake_sketch.rs
              -L ${nav_shared_dir} -l navbake_runtime -C link-arg=-Wl,-rpath,${nav_shared_dir}
              -o ${CMAKE_CURRENT_BINARY_DIR}/navbake_sketch_rs)
    set_tests_properties(c_api.bindings.rust.build PROPERTIES FIXTURES_SETUP nav_rust_sketch)
    add_test(NAME c_api.bindings.rust.run COMMAND ${CMAKE_CURRENT_BINARY_DIR}/navbake_sketch_rs ${nav_c_sample_nav})
    set_tests_properties(c_api.bindings.rust.run PROPERTIES FIXTURES_REQUIRED "nav_rust_sketch;nav_c_sample_nav"
      PASS_REGULAR_EXPRESSION "${nav_plaza_path_regex}junk: corrupt: ")
  endif()
  find_program(NAV_MCS mcs)
  find_program(NAV_MONO mono)
  if(NAV_MCS AND NAV_MONO AND NOT NAV_SANITIZE)
    add_test(NAME c_api.bindings.csharp.build
      COMMAND ${NAV_MCS} -out:${CMAKE_CURRENT_BINARY_DIR}/navbake_sketch.exe ${CMAKE_CURRENT_SOURCE_DIR}/bindings/NavbakeSketch.cs)
    set_tests_properties(c_api.bindings.csharp.build PROPERTIES FIXTURES_SETUP nav_csharp_sketch)
    add_test(NAME c_api.bindings.csharp.run COMMAND ${NAV_MONO} ${CMAKE_CURRENT_BINARY_DIR}/navbake_sketch.exe ${nav_c_sample_nav})
    set_tests_properties(c_api.bindings.csharp.run PROPERTIES FIXTURES_REQUIRED "nav_csharp_sketch;nav_c_sample_nav"
      ENVIRONMENT "LD_LIBRARY_PATH=${nav_shared_dir}" PASS_REGULAR_EXPRESSION "${nav_plaza_path_regex}")
  else()
    message(STATUS "navbake: no mcs and mono: the C# sketch of docs/c-api.md is not built (apt-get install mono-mcs mono-runtime)")
  endif()
endif()

# The ABI check: the exported symbols of libnavbake_runtime.so against abi/symbols.txt and the
# version history abi/versions.txt (runtime/c_api/abi/abi_check.cmake says the rules).
set(nav_abi_dir ${PROJECT_SOURCE_DIR}/runtime/c_api/abi)
add_test(NAME c_api.abi
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:navbake_runtime_shared> -DNM=${CMAKE_NM}
          -DHEADER=${PROJECT_SOURCE_DIR}/runtime/c_api/include/nav/c/navbake.h
          -DSYMBOLS=${nav_abi_dir}/symbols.txt -DVERSIONS=${nav_abi_dir}/versions.txt
          -P ${nav_abi_dir}/abi_check.cmake)
set_tests_properties(c_api.abi PROPERTIES LABELS abi)

nav_check_test_sources()
