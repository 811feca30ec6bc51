#!/usr/bin/env bash
# One-step set-up on a fresh Debian 12 machine (run as root): installs the
# Debian packages vdt needs (skipped when present), configures and builds
# Release into ./build. Usage: scripts/setup.sh [extra cmake -D options]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libopenmesh-dev libglm-dev libtbb-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libcgal-dev libgmp-dev libmpfr-dev
  libosmesa6-dev python3-glad libstb-dev libimgui-dev libglfw3-dev xvfb xauth
  qhull-bin tetgen # reference tools: tests and benchmarks compare against them
  gmsh python3-gmsh python3-meshio # Gmsh and meshio open the files vdt writes; Gmsh makes test domains
  python3-netgen   # bench/compare_optimisers.py: Netgen's optimiser on the same raw mesh
  xdotool          # real mouse clicks and drags in the window tests
  clang-format     # the test command checks every file against .clang-format
  clang-14 libclang-rt-14-dev # the fuzzers (scripts/fuzz.sh, CI): clang's libFuzzer, ASan and UBSan runtimes
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j "$(nproc)"
