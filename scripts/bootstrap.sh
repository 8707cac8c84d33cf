#!/usr/bin/env bash
# Sets everything up on a fresh Debian bookworm machine (as root) and runs one job:
#   bash scripts/bootstrap.sh demo   # apt dependencies, Release build, the paper demo
#   bash scripts/bootstrap.sh test   # apt dependencies, Release build, every test (CTest)
set -euo pipefail
cd "$(dirname "$0")/.."
job="${1:-demo}"
case "$job" in demo | test) ;; *) echo "usage: $0 demo|test" >&2; exit 2 ;; esac

source scripts/packages.sh
packages=("${ILC_BUILD_PACKAGES[@]}")
# The tests also check the SciPy peer of bench/peers (its right-hand side against the reference data).
if [ "$job" = test ]; then packages+=(python3-numpy python3-scipy python3-yaml doxygen); fi
install_missing "${packages[@]}"

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
if [ "$job" = demo ]; then
  ./build/app/ilc simulate --out results/paper_2link
else
  ctest --test-dir build --output-on-failure -j "$(nproc)"
fi
