#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS]: runs the libFuzzer targets longer than CI does (default one hour
# each, side by side), under AddressSanitizer + UndefinedBehaviorSanitizer, in build-fuzz/.
# The working corpus grows in build-fuzz/corpus/<target>/ and is kept between runs; crashing
# inputs land in build-fuzz/artifacts/ (copy them to tests/fuzz/regressions/, see its README).
# It is scripts/sanitize.sh's fuzz step with a longer budget; docs/robustness.md has more.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NAV_FUZZ_SECONDS="${1:-${NAV_FUZZ_SECONDS:-3600}}" NAV_SANITIZE_STEPS=fuzz exec "$ROOT/scripts/sanitize.sh"
