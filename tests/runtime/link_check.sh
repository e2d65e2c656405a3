#!/bin/sh
# link_check.sh EXE LINK_LIBS_FILE: fails when EXE loads, or the CMake link line of nav::runtime,
# nav::dynamic or nav::format names, anything of the baker or the tools (Embree, assimp, CLI11,
# nlohmann-json, nav_bake).
set -u
exe=$1
linklibs=$2
deps=$(ldd "$exe") || { echo "ldd failed on $exe"; exit 1; }
echo "$deps"
if echo "$deps" | grep -iE 'embree|assimp|cli11|tbb'; then
  echo "FAIL: $exe loads a bake-time library"; exit 1
fi
[ -s "$linklibs" ] || { echo "FAIL: $linklibs is missing"; exit 1; }
cat "$linklibs"
if grep -iE 'bake|embree|assimp|cli11|nlohmann' "$linklibs"; then
  echo "FAIL: a runtime library's link line names a bake-time or tool library"; exit 1
fi
echo "ok: runtime-only link line"
