#!/usr/bin/env bash
# scripts/sanitize.sh [--repeat N]: the sanitizer part of CI. Self-contained and idempotent: it
# configures and builds its own trees beside the source and installs nothing.
#   build-asan/  every target with -DNAV_SANITIZE=address,undefined; the whole ctest suite runs
#   build-tsan/  -DNAV_SANITIZE=thread; the test cases tagged [concurrency] run
#   build-fuzz/  the libFuzzer targets (tests/fuzz) under ASan + UBSan, each for a bounded time
# --repeat N builds once, then runs the asan and tsan steps' tests N times in a row (the fuzz step
# once: it is bounded by time, not by runs) and prints how many of the N runs failed: a way to
# see a flaky test or a report that comes only sometimes. Default 1.
# Exits non-zero when a build fails, a test fails, any sanitizer reports (also from child
# processes such as navbake started by the CLI tests: reports go to log files that are checked),
# or a fuzzer finds a crash. Prints every command it runs and a timing summary.
#
# Needs (Debian 12): g++ (its libasan, libubsan, libtsan) for the ASan and TSan trees, clang and
# libclang-rt-14-dev (libFuzzer) for the fuzz tree, plus the project's own build dependencies.
# docs/robustness.md describes each step.
#
# Environment (all optional):
#   NAV_SANITIZE_STEPS  which steps to run, default "asan tsan fuzz"
#   NAV_FUZZ_SECONDS    seconds per fuzzer, default 60 (the fuzzers run side by side)
#   NAV_JOBS            build and ctest parallelism, default 2
#   NAV_CC, NAV_CXX     compilers of the asan and tsan trees, default gcc / g++ (the project's
#                       compiler; clang 14 lacks C++20 lambda captures of structured bindings)
#   NAV_FUZZ_CC, NAV_FUZZ_CXX  compilers of the fuzz tree, default clang / clang++ (must be clang)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
STEPS="${NAV_SANITIZE_STEPS:-asan tsan fuzz}"
REPEAT=1
# ThreadSanitizer cannot see the synchronization inside Debian's uninstrumented libembree3 and
# libtbb: the file says what it suppresses and why (docs/robustness.md, "Embree and ThreadSanitizer").
TSAN_SUPPRESSIONS="$ROOT/tests/sanitizers/tsan_suppressions.txt"
FUZZ_SECONDS="${NAV_FUZZ_SECONDS:-60}"
JOBS="${NAV_JOBS:-2}"
CC_BIN="${NAV_CC:-gcc}"
CXX_BIN="${NAV_CXX:-g++}"
FUZZ_CC_BIN="${NAV_FUZZ_CC:-clang}"
FUZZ_CXX_BIN="${NAV_FUZZ_CXX:-clang++}"
# -O1 keeps sanitized code fast enough to test and quick to compile; -g1 gives line numbers.
OPT_FLAGS="-O1 -g1"

SUMMARY=()
FAILED=0

run() {
  echo "+ $*" >&2
  "$@"
}

note() { echo "sanitize.sh: $*" >&2; }

# record STEP STATUS SECONDS: one summary line; a non-zero status marks the run failed.
record() {
  SUMMARY+=("$(printf '%-28s %-6s %5ss' "$1" "$([ "$2" -eq 0 ] && echo ok || echo FAILED)" "$3")")
  if [ "$2" -ne 0 ]; then FAILED=1; fi
}

# timed STEP CMD...: runs a command, records its status and wall time, never aborts the script.
timed() {
  local step="$1" start status
  shift
  start=$(date +%s)
  set +e
  "$@"
  status=$?
  set -e
  record "$step" "$status" "$(( $(date +%s) - start ))"
  return 0
}

# repeat_note STEP I: says which of the REPEAT runs starts (only when there is more than one).
repeat_note() {
  if [ "$REPEAT" -gt 1 ]; then note "$1: run $2 of $REPEAT"; fi
}

# count_run STEP STATUS: tallies a run of STEP's tests; returns STATUS.
declare -A RUNS_FAILED=()
count_run() {
  if [ "$2" -ne 0 ]; then
    RUNS_FAILED[$1]=$(( ${RUNS_FAILED[$1]:-0} + 1 ))
    note "$1: this run FAILED"
  fi
  return "$2"
}

require_tool() {
  if ! command -v "$1" > /dev/null 2>&1; then
    note "$1 not found: install the Debian packages: $2"
    exit 1
  fi
}

# configure DIR SANITIZERS CC CXX [extra cmake args...]
configure() {
  local dir="$1" sanitizers="$2" cc="$3" cxx="$4"
  shift 4
  # A tree configured with other compilers or sanitizers is started afresh (CMake cannot switch).
  local stamp="$cc $cxx $sanitizers $*"
  if [ -f "$dir/nav-sanitize.stamp" ] && [ "$(cat "$dir/nav-sanitize.stamp")" != "$stamp" ]; then
    run rm -rf "$dir"
  elif [ -d "$dir" ] && [ ! -f "$dir/nav-sanitize.stamp" ]; then
    run rm -rf "$dir"
  fi
  mkdir -p "$dir"
  echo "$stamp" > "$dir/nav-sanitize.stamp"
  local command=(cmake -S "$ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
    -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx"
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="$OPT_FLAGS" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$OPT_FLAGS"
    -DNAV_SANITIZE="$sanitizers" "$@")
  echo "+ ${command[*]} > $dir/configure.log" >&2
  "${command[@]}" > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log" >&2; return 1; }
}

# Sanitizer reports go to files under LOG_DIR (log_path), so that reports from child processes
# are seen even when the test that started them passed. check_reports fails if any exist.
sanitizer_env() {
  local logs="$1"
  rm -rf "$logs"
  mkdir -p "$logs"
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0:log_path=$logs/asan"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:history_size=4:suppressions=$TSAN_SUPPRESSIONS:log_path=$logs/tsan"
}

check_reports() {
  local logs="$1" found
  found=$(find "$logs" -type f -size +0 | sort)
  if [ -n "$found" ]; then
    note "$(echo "$found" | wc -l) sanitizer report(s) in $logs; the first three:"
    for f in $(echo "$found" | head -n 3); do
      echo "----- $f" >&2
      head -n 60 "$f" >&2
    done
    note "each report's first line:"
    for f in $found; do echo "  $(basename "$f"): $(grep -m1 -E 'ERROR|runtime error|WARNING' "$f")" >&2; done
    return 1
  fi
}

step_asan() {
  local dir="$ROOT/build-asan"
  configure "$dir" "address,undefined" "$CC_BIN" "$CXX_BIN" || return 1
  run cmake --build "$dir" -j "$JOBS" || return 1
  # Executables of targets that no longer exist would be taken for [concurrency] tests below.
  run ninja -C "$dir" -t cleandead > /dev/null || return 1
  local status=0 i
  for i in $(seq 1 "$REPEAT"); do
    sanitizer_env "$dir/sanitizer-logs"
    repeat_note asan "$i"
    local runStatus=0
    run ctest --test-dir "$dir" -j "$JOBS" --output-on-failure --timeout 900 || runStatus=1
    check_reports "$dir/sanitizer-logs" || runStatus=1
    count_run asan "$runStatus" || status=1
  done
  return $status
}

# The Catch2 executables of build-asan that hold [concurrency] test cases.
concurrency_targets() {
  local exe names
  for exe in "$ROOT"/build-asan/tests/*/nav_tests_*; do
    [ -x "$exe" ] || continue
    # Catch2 2 exits with the number of tests it listed, so only the output counts.
    names=$(ASAN_OPTIONS=detect_leaks=0 "$exe" "[concurrency]" --list-test-names-only 2> /dev/null || true)
    if [ -n "$(printf '%s' "$names" | tr -d '[:space:]')" ]; then
      basename "$exe"
    fi
  done
}

step_tsan() {
  local dir="$ROOT/build-tsan" targets status=0 target exe
  if ! compgen -G "$ROOT/build-asan/tests/*/nav_tests_*" > /dev/null; then
    note "build-asan has no test executables to look for [concurrency] tests in: run the asan step first"
    return 1
  fi
  targets=$(concurrency_targets)
  if [ -z "$targets" ]; then
    note "no test case is tagged [concurrency] yet (looked in build-asan/tests): nothing to run under TSan"
    return 0
  fi
  configure "$dir" "thread" "$CC_BIN" "$CXX_BIN" || return 1
  # shellcheck disable=SC2086
  run cmake --build "$dir" -j "$JOBS" --target $targets || return 1
  local i
  for i in $(seq 1 "$REPEAT"); do
    sanitizer_env "$dir/sanitizer-logs"
    repeat_note tsan "$i"
    local runStatus=0
    for target in $targets; do
      exe=$(find "$dir/tests" -type f -name "$target" | head -n 1)
      (cd "$ROOT" && run "$exe" "[concurrency]") || runStatus=1
    done
    check_reports "$dir/sanitizer-logs" || runStatus=1
    count_run tsan "$runStatus" || status=1
  done
  return $status
}

# run_fuzzer NAME SEED_DIR...: NAME for FUZZ_SECONDS; the working corpus persists in build-fuzz/corpus.
run_fuzzer() {
  local name="$1" dir="$ROOT/build-fuzz"
  shift
  mkdir -p "$dir/corpus/$name" "$dir/artifacts"
  run "$dir/tests/fuzz/$name" -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/$name-" "$dir/corpus/$name" "$@" \
    > "$dir/$name.log" 2>&1
}

step_fuzz() {
  local dir="$ROOT/build-fuzz" status=0 navPid tilePid
  configure "$dir" "address,undefined" "$FUZZ_CC_BIN" "$FUZZ_CXX_BIN" -DNAV_BUILD_FUZZERS=ON -DNAV_BUILD_TESTS=OFF -DNAV_BUILD_TOOLS=OFF \
    -DNAV_BUILD_SAMPLES=OFF -DNAV_BUILD_BAKE=OFF || return 1
  run cmake --build "$dir" -j "$JOBS" --target fuzz_nav_file fuzz_tile fuzz_point_graph nav_fuzz_corpus || return 1
  rm -rf "$dir/seeds"
  run "$dir/tests/fuzz/nav_fuzz_corpus" "$dir/seeds" || return 1
  # Real files beside the hand-made ones: the golden v1 file of the format tests, and the sample
  # levels baked by the ASan tree's navbake when that step ran first.
  cp "$ROOT"/tests/format/golden/*.nav "$dir/seeds/nav/" 2> /dev/null || true
  if [ -x "$ROOT/build-asan/cli/navbake" ]; then
    for level in "$ROOT"/samples/levels/*.glb; do
      ASAN_OPTIONS=detect_leaks=0 run "$ROOT/build-asan/cli/navbake" "$level" -o "$dir/seeds/nav/$(basename "$level" .glb).nav" \
        --preset recast-demo --quiet || note "could not bake $level as a seed (continuing)"
    done
  fi
  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # Side by side: one core each.
  run_fuzzer fuzz_nav_file "$dir/seeds/nav" & navPid=$!
  run_fuzzer fuzz_tile "$dir/seeds/tile" & tilePid=$!
  wait "$navPid" || { status=1; note "fuzz_nav_file failed:"; tail -n 60 "$dir/fuzz_nav_file.log" >&2; }
  wait "$tilePid" || { status=1; note "fuzz_tile failed:"; tail -n 60 "$dir/fuzz_tile.log" >&2; }
  # The point-graph reader after them, for half the time (a small grammar).
  local fullSeconds="$FUZZ_SECONDS"
  FUZZ_SECONDS=$(( (FUZZ_SECONDS + 1) / 2 ))
  run_fuzzer fuzz_point_graph "$ROOT/tests/fuzz/graph_seeds" || { status=1; note "fuzz_point_graph failed:"; tail -n 60 "$dir/fuzz_point_graph.log" >&2; }
  FUZZ_SECONDS="$fullSeconds"
  grep -h -E "^Done|stat::number_of_executed_units|cov:.*DONE" "$dir/fuzz_nav_file.log" "$dir/fuzz_tile.log" \
    "$dir/fuzz_point_graph.log" >&2 || true
  if [ "$status" -ne 0 ]; then
    note "crashing inputs are in $dir/artifacts/: copy them to tests/fuzz/regressions/ (see its README.md)"
  fi
  return $status
}

# The body is a function so that bash has parsed the whole script before anything runs.
main() {
  while [ $# -gt 0 ]; do
    case "$1" in
      --repeat)
        if [ $# -lt 2 ] || ! [[ "$2" =~ ^[1-9][0-9]*$ ]]; then note "--repeat takes a run count >= 1"; exit 2; fi
        REPEAT="$2"; shift 2 ;;
      -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
      *) note "unknown argument '$1' (usage: sanitize.sh [--repeat N])"; exit 2 ;;
    esac
  done
  require_tool cmake "cmake"
  require_tool ninja "ninja-build"
  local step start
  start=$(date +%s)
  for step in $STEPS; do
    case "$step" in
      asan) require_tool "$CXX_BIN" "g++"; timed "asan+ubsan: build + ctest" step_asan ;;
      tsan) require_tool "$CXX_BIN" "g++"; timed "tsan: [concurrency] tests" step_tsan ;;
      fuzz) require_tool "$FUZZ_CXX_BIN" "clang libclang-rt-14-dev"; timed "fuzz: 2 x ${FUZZ_SECONDS}s + $(( (FUZZ_SECONDS + 1) / 2 ))s (asan+ubsan)" step_fuzz ;;
      *) note "unknown step '$step' (steps: asan tsan fuzz)"; exit 2 ;;
    esac
  done
  echo "sanitize.sh summary:"
  printf '  %s\n' "${SUMMARY[@]}"
  if [ "$REPEAT" -gt 1 ]; then
    for step in $STEPS; do
      case "$step" in asan|tsan) echo "  $step: ${RUNS_FAILED[$step]:-0} of $REPEAT runs failed" ;; esac
    done
  fi
  echo "  total $(( $(date +%s) - start ))s"
  if [ "$FAILED" -ne 0 ]; then
    echo "sanitize.sh: FAILED"
    exit 1
  fi
  echo "sanitize.sh: all clean"
}

main "$@"; exit
