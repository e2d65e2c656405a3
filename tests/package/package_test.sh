#!/usr/bin/env bash
# package_test.sh STEP: one package test (tests/package/CMakeLists.txt sets the NAV_* variables).
#   install           installs the build tree into prefix/ and, runtime component only, into
#                     prefix-runtime/ (a navbake without the baker)
#   find_runtime      find_package(navbake 0.1 COMPONENTS runtime) builds and runs the runtime
#                     example; the consumer finds and links nothing of the baker
#   find_bake         find_package(navbake 0.1 COMPONENTS bake) builds a bake tool that bakes a
#                     small level
#   find_errors       version and component requests navbake cannot meet fail, and say why
#   add_subdirectory  navbake built from source inside a game, runtime only
#   pkg_config        `pkg-config --cflags --libs navbake-runtime` (and navbake-bake) build the
#                     same programs
#   find_c            find_package(navbake 0.1 COMPONENTS runtime) and nav::runtime_shared build
#                     the C example (C99) against libnavbake_runtime.so; it runs from the prefix
#   pkg_config_c      `pkg-config --cflags --libs navbake-runtime-shared` builds the C example
#                     with the C compiler alone; it loads the installed libnavbake_runtime.so.2
set -euo pipefail

step=$1
work=$NAV_PACKAGE_WORK
prefix=$work/prefix
runtime_prefix=$work/prefix-runtime
here=$NAV_SOURCE_DIR/tests/package
example=$NAV_SOURCE_DIR/samples/runtime_example/main.cpp
c_example=$NAV_SOURCE_DIR/samples/c_example/main.c

fail() { echo "FAIL: $*"; exit 1; }

# configure NAME SOURCE_DIR [cmake args...]: configures a consumer afresh in work/NAME.
configure() {
  local name=$1 source=$2
  shift 2
  rm -rf "${work:?}/$name"
  local launcher=()
  if [ -n "${NAV_LAUNCHER:-}" ]; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$NAV_LAUNCHER" -DCMAKE_C_COMPILER_LAUNCHER="$NAV_LAUNCHER")
  fi
  env -u CMAKE_BUILD_TYPE -u CMAKE_PREFIX_PATH "$NAV_CMAKE" -S "$source" -B "$work/$name" \
    -G "$NAV_GENERATOR" -DCMAKE_MAKE_PROGRAM="$NAV_MAKE_PROGRAM" \
    -DCMAKE_CXX_COMPILER="$NAV_CXX" "${launcher[@]}" \
    -DCMAKE_C_COMPILER="$NAV_CC" -DNAV_EXAMPLE_SOURCE="$example" -DNAV_C_EXAMPLE_SOURCE="$c_example" "$@"
}

# no_bake_dependency DIR: DIR's CMake cache and link commands name nothing of the baker.
no_bake_dependency() {
  local dir=$1
  if grep -iE '^(assimp|embree|eigen3|nlohmann_json|cli11)_DIR' "$dir/CMakeCache.txt"; then
    fail "a runtime consumer looked for a bake dependency"
  fi
  local commands
  if [ -f "$dir/build.ninja" ]; then
    commands=$("$NAV_MAKE_PROGRAM" -C "$dir" -t commands game)
  else
    commands=$(cat "$dir/CMakeFiles/game.dir/link.txt")
  fi
  if echo "$commands" | grep -iE 'assimp|embree|nav_bake|tbb'; then
    fail "a runtime consumer links a bake library"
  fi
}

# run_example EXE: the runtime example finds a path across the four tiles of the golden .nav.
run_example() {
  local output
  output=$("$1" "$NAV_TEST_NAV" 1 0 1 10 0 6) || fail "$1 exited $?"
  echo "$output"
  echo "$output" | grep -qE '^status ok, [0-9]+ points' || fail "$1 found no path"
}

# run_c_example EXE: the C example finds the same path and loads the installed shared library.
run_c_example() {
  local output
  output=$("$1" "$NAV_TEST_NAV" 1 0 1 10 0 6) || fail "$1 exited $?"
  echo "$output"
  echo "$output" | grep -qE '^status ok, [0-9]+ points' || fail "$1 found no path"
  local loaded
  loaded=$(ldd "$1" | grep libnavbake_runtime) || fail "$1 does not load libnavbake_runtime.so"
  echo "$loaded"
  case $loaded in
    *"$prefix"/*) ;;
    *) fail "$1 loads libnavbake_runtime.so from outside the prefix: $loaded" ;;
  esac
}

# write_level FILE: a 20 m square floor as OBJ, for the bake consumers.
write_level() {
  printf 'v 0 0 0\nv 20 0 0\nv 20 0 20\nv 0 0 20\nf 1 3 2\nf 1 4 3\n' > "$1"
}

case $step in
  install)
    rm -rf "$prefix" "$runtime_prefix"
    "$NAV_CMAKE" --install "$NAV_BINARY_DIR" --prefix "$prefix"
    "$NAV_CMAKE" --install "$NAV_BINARY_DIR" --prefix "$runtime_prefix" --component runtime
    ;;

  find_runtime)
    configure find_runtime "$here/find_runtime" -DCMAKE_PREFIX_PATH="$prefix"
    "$NAV_CMAKE" --build "$work/find_runtime"
    no_bake_dependency "$work/find_runtime"
    run_example "$work/find_runtime/game"
    ;;

  find_bake)
    configure find_bake "$here/find_bake" -DCMAKE_PREFIX_PATH="$prefix"
    "$NAV_CMAKE" --build "$work/find_bake"
    write_level "$work/find_bake/floor.obj"
    "$work/find_bake/bake_consumer" "$work/find_bake/floor.obj" "$work/find_bake/floor.nav"
    ;;

  find_errors)
    configure find_errors "$here/find_errors" -DCMAKE_PREFIX_PATH="$prefix" -DNAV_BAKE_INSTALLED="$NAV_BAKE"
    configure find_errors_runtime "$here/find_errors" -DCMAKE_PREFIX_PATH="$runtime_prefix" -DNAV_BAKE_INSTALLED=OFF
    # REQUIRED COMPONENTS bake where only the runtime is installed: configure fails and says why.
    if output=$(configure find_bake_runtime "$here/find_bake" -DCMAKE_PREFIX_PATH="$runtime_prefix" 2>&1); then
      echo "$output"
      fail "find_package(navbake REQUIRED COMPONENTS bake) succeeded without the bake component"
    fi
    echo "$output" | grep -q "the bake component is not installed" || { echo "$output"; fail "no reason given"; }
    echo "ok: REQUIRED COMPONENTS bake without the bake component fails with the reason"
    ;;

  add_subdirectory)
    configure add_subdirectory "$here/add_subdirectory" -DNAV_SOURCE_DIR="$NAV_SOURCE_DIR" -DCMAKE_C_COMPILER="$NAV_CC"
    "$NAV_CMAKE" --build "$work/add_subdirectory" --target game -j 2
    no_bake_dependency "$work/add_subdirectory"
    run_example "$work/add_subdirectory/game"
    ;;

  pkg_config)
    pcdir=$(dirname "$(find "$prefix" -name navbake-runtime.pc)")
    export PKG_CONFIG_PATH=$pcdir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
    out=$work/pkg_config
    rm -rf "$out" && mkdir -p "$out"
    flags=$("$NAV_PKG_CONFIG" --cflags --libs navbake-runtime)
    echo "navbake-runtime: $flags"
    # shellcheck disable=SC2086 # the flags are words
    "$NAV_CXX" -std=c++20 "$example" $flags -o "$out/example"
    run_example "$out/example"
    if [ "$NAV_BAKE" = ON ]; then
      flags=$("$NAV_PKG_CONFIG" --cflags --libs navbake-bake)
      echo "navbake-bake: $flags"
      # shellcheck disable=SC2086
      "$NAV_CXX" -std=c++20 "$here/find_bake/bake_consumer.cpp" $flags -o "$out/bake_consumer"
      write_level "$out/floor.obj"
      "$out/bake_consumer" "$out/floor.obj" "$out/floor.nav"
    fi
    ;;

  find_c)
    configure find_c "$here/find_c" -DCMAKE_PREFIX_PATH="$prefix"
    "$NAV_CMAKE" --build "$work/find_c"
    run_c_example "$work/find_c/c_game"
    ;;

  pkg_config_c)
    pcdir=$(dirname "$(find "$prefix" -name navbake-runtime-shared.pc)")
    export PKG_CONFIG_PATH=$pcdir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
    out=$work/pkg_config_c
    rm -rf "$out" && mkdir -p "$out"
    flags=$("$NAV_PKG_CONFIG" --cflags --libs navbake-runtime-shared)
    libdir=$("$NAV_PKG_CONFIG" --variable=libdir navbake-runtime-shared)
    echo "navbake-runtime-shared: $flags (libdir $libdir)"
    [ -e "$libdir/libnavbake_runtime.so.2" ] || fail "no libnavbake_runtime.so.2 in $libdir"
    # shellcheck disable=SC2086 # the flags are words
    "$NAV_CC" -std=c99 -Wall -Wextra -pedantic -Werror "$c_example" $flags -Wl,-rpath,"$libdir" -o "$out/c_example"
    run_c_example "$out/c_example"
    ;;

  *)
    fail "unknown step '$step'"
    ;;
esac
echo "ok: package.$step"
