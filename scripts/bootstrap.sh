#!/usr/bin/env bash
# Installs every Debian 12 package navbake needs to build, test and fuzz, when any is missing.
# Idempotent and quick when everything is there. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  zlib1g-dev                      # assimp's CMake package links libz.so but Debian's libassimp-dev does not pull it in
  libassimp-dev libembree-dev libeigen3-dev libzstd-dev libcli11-dev catch2 nlohmann-json3-dev
  clang libclang-rt-14-dev llvm   # sanitizers and libFuzzer (scripts/sanitize.sh)
  clang-format                    # scripts/check-format.sh (clang-format-14)
  assimp-testmodels               # broken glTF files for the robustness tests
  time                            # /usr/bin/time -v for memory measurements
  librecast-dev                   # Recast/Detour for navbench bake --recast (side by side on this machine)
  mono-mcs mono-runtime           # compiles and runs docs/c-api.md's C# P/Invoke sketch (tests/c_api/bindings)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
