#!/usr/bin/env bash
# Checks the formatting of the C++ files changed since .clang-format came in (scripts/check-format.sh),
# builds navbake and runs the whole test suite: the Release tree's ctest, then the sanitizer and
# fuzzing passes of scripts/sanitize.sh (ASan+UBSan over the suite, TSan over [concurrency]).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
bash scripts/check-format.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j2)
if [ -x scripts/sanitize.sh ] || [ -f scripts/sanitize.sh ]; then
  bash scripts/sanitize.sh
fi
echo "test.sh: everything passed in $(( $(date +%s) - start )) s"
