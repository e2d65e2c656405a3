#!/usr/bin/env bash
# Builds navbake and runs the whole test suite: the Release tree's ctest, then the sanitizer and
# fuzzing passes of scripts/sanitize.sh (ASan+UBSan over the suite, TSan over [concurrency]).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/build.sh
(cd build && ctest --output-on-failure -j2)
if [ -x scripts/sanitize.sh ] || [ -f scripts/sanitize.sh ]; then
  bash scripts/sanitize.sh
fi
echo "test.sh: everything passed in $(( $(date +%s) - start )) s"
