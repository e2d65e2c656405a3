#!/usr/bin/env bash
# Runs every benchmark of docs/benchmarks.md on the five levels of ../shared (bake on 1 and 2
# threads, queries on 1 and 2 threads, hot swap against a radius-0.7 bake of the same level with
# the writer at normal and at background priority)
# and prints one table line per measurement beside Recast/Detour's reference figures.
# Usage: bash scripts/bench.sh [OUT_DIR]   (default build/bench; JSON of every run is kept there)
# The same figures go to OUT_DIR/<cpu>/bake.csv, query.csv and hotswap.csv (<cpu>: lscpu's model
# name, lower case, dashes for spaces). NAV_SHARED_DIR names shared/ when it is not ../shared.
# Run it on an idle machine: wall times on a shared one say more about the load than the code.
set -euo pipefail
cd "$(dirname "$0")/.."
shared=${NAV_SHARED_DIR:-../shared}
[[ -d $shared/levels ]] || { echo "bench.sh: $shared/levels not found (the benchmarks need ../shared)" >&2; exit 2; }
out=${1:-build/bench}
mkdir -p "$out"
cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1 | tr 'A-Z' 'a-z' | tr -cs 'a-z0-9' '-' | sed 's/^-*//; s/-*$//')
csv="$out/${cpu:-unknown-cpu}"
mkdir -p "$csv"
echo "level,bake_ms_1t,bake_ms_2t,recast_reference_ms,recast_here_ms_1t,recast_here_ms_2t,first_bake_ms_1t,first_bake_ms_2t" > "$csv/bake.csv"
echo "level,median_us_1t,detour_reference_median_us,queries_per_s_1t,queries_per_s_2t" > "$csv/query.csv"
echo "level,writer_nice,changed_tiles,queries,failed,swaps_per_s,p99_us,p99_us_while_swapping,swap_p99_us" > "$csv/hotswap.csv"
bash scripts/build.sh navbake navbench > "$out/build.log" 2>&1 || { tail -40 "$out/build.log"; exit 1; }
bin=build/cli
levels=(dungeon nav_test undulating ctf_inyard oa_dm5)

# The value of "key" in a JSON file navbench wrote (numbers only, first match).
field() { grep -o "\"$2\": *[-0-9.e+]*" "$1" | head -1 | sed 's/.*: *//'; }

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), commit $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo
# Recast's solo bake side by side (navbench bake --recast) when navbench was built with librecast-dev.
recast_flag=()
if "$bin/navbench" bake "$shared/levels/dungeon.glb" --repeat 1 --recast --json > /dev/null 2>&1; then recast_flag=(--recast); fi
echo "| level | bake ms 1 thread | bake ms 2 threads | Recast solo ms (reference) | 1t / reference | 2t / reference | Recast solo ms here | 1t / here | 2t / here | first bake ms 1t / 2t |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for level in "${levels[@]}"; do
  for threads in 1 2; do
    "$bin/navbench" bake "$shared/levels/$level.glb" --preset recast-demo --threads "$threads" --repeat 7 --json \
      "${recast_flag[@]}" > "$out/bake_${level}_t$threads.json"
  done
  one=$(field "$out/bake_${level}_t1.json" bake_ms)
  two=$(field "$out/bake_${level}_t2.json" bake_ms)
  recast=$(field "$out/bake_${level}_t1.json" recast_solo_bake_ms)
  here1=$(field "$out/bake_${level}_t1.json" solo_bake_ms)
  here2=$(field "$out/bake_${level}_t2.json" solo_bake_ms)
  first1=$(field "$out/bake_${level}_t1.json" first_bake_ms)
  first2=$(field "$out/bake_${level}_t2.json" first_bake_ms)
  awk -v l="$level" -v a="$one" -v b="$two" -v r="$recast" -v h1="${here1:-0}" -v h2="${here2:-0}" \
      -v f1="$first1" -v f2="$first2" -v csv="$csv/bake.csv" 'BEGIN {
    printf "| %s | %.1f | %.1f | %.1f | %.2fx | %.2fx |", l, a, b, r, a / r, b / r
    if (h1 > 0) printf " %.1f | %.2fx | %.2fx |", h1, a / h1, b / h2; else printf " - | - | - |"
    printf " %.1f / %.1f |\n", f1, f2
    printf "%s,%s,%s,%s,%s,%s,%s,%s\n", l, a, b, r, h1, h2, f1, f2 >> csv }'
done

echo
echo "| level | median us 1 thread | Detour median us | ours / Detour | queries/s 1 thread | queries/s 2 threads | scaling |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for level in "${levels[@]}"; do
  nav="$out/$level.nav"
  "$bin/navbake" "$shared/levels/$level.glb" -o "$nav" --preset recast-demo --quiet
  pairs="$shared/reference/${level}_recastdemo.pairs"
  for threads in 1 2; do
    "$bin/navbench" query "$nav" --pairs "$pairs" --threads "$threads" --repeat 5 --json > "$out/query_${level}_t$threads.json"
  done
  median=$(field "$out/query_${level}_t1.json" median_us)
  detour=$(grep -o '"query_median_us": *[0-9.]*' "$shared/reference/${level}_recastdemo.json" | sed 's/.*: *//')
  qps1=$(field "$out/query_${level}_t1.json" queries_per_s)
  qps2=$(field "$out/query_${level}_t2.json" queries_per_s)
  awk -v l="$level" -v m="$median" -v d="$detour" -v a="$qps1" -v b="$qps2" \
    -v csv="$csv/query.csv" 'BEGIN { printf "| %s | %.2f | %.2f | %.2fx | %.0f | %.0f | %.2fx |\n", l, m, d, m / d, a, b, b / a
    printf "%s,%s,%s,%s,%s\n", l, m, d, a, b >> csv }'
done

echo
echo "| level | writer | changed tiles | queries | failed | swaps/s | p99 us at rest | p99 us swapping | ratio | swap p99 us |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for level in "${levels[@]}"; do
  nav="$out/$level.nav"
  other="$out/${level}_r07.nav"
  "$bin/navbake" "$shared/levels/$level.glb" -o "$other" --preset recast-demo --agent-radius 0.7 --quiet
  for nice in 0 19; do
    json="$out/hotswap_${level}_nice$nice.json"
    "$bin/navbench" hotswap "$nav" --with "$other" --threads 2 --seconds 6 --writer-nice "$nice" --json > "$json"
    awk -v l="$level" -v n="nice $nice" -v c="$(field "$json" changed_tiles)" -v q="$(field "$json" queries)" \
      -v f="$(field "$json" failed)" -v s="$(field "$json" swaps_per_s)" -v r="$(field "$json" p99_us)" \
      -v w="$(field "$json" p99_us_while_swapping)" -v p="$(field "$json" swap_p99_us)" \
      -v csv="$csv/hotswap.csv" -v k="$nice" \
      'BEGIN { printf "| %s | %s | %d | %d | %d | %.0f | %.1f | %.1f | %.2fx | %.1f |\n", l, n, c, q, f, s, r, w, w / r, p
        printf "%s,%s,%s,%s,%s,%s,%s,%s,%s\n", l, k, c, q, f, s, r, w, p >> csv }'
  done
done
