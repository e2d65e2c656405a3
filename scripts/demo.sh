#!/usr/bin/env bash
# The main job on a bundled sample level: bake samples/levels/courtyard.glb to a tiled .nav,
# summarise it, and find one smoothed path through it with the runtime-only example program.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build
bash scripts/build.sh navbake navinspect navbake_runtime_example > build/build.log 2>&1 || { tail -40 build/build.log; exit 1; }
mkdir -p out
./build/cli/navbake samples/levels/courtyard.glb -o out/courtyard.nav --quiet --stats-json out/courtyard.stats.json
./build/cli/navinspect info out/courtyard.nav
./build/samples/runtime_example/navbake_runtime_example out/courtyard.nav
