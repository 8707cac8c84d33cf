#!/usr/bin/env bash
# Sets everything up on a fresh Debian bookworm machine (as root) and runs one job:
#   bash scripts/bootstrap.sh demo   # apt dependencies, Release build, the paper demo
#   bash scripts/bootstrap.sh test   # apt dependencies, Release build, every test (CTest)
set -euo pipefail
cd "$(dirname "$0")/.."
job="${1:-demo}"
case "$job" in demo | test) ;; *) echo "usage: $0 demo|test" >&2; exit 2 ;; esac

packages=(g++ make cmake ninja-build libeigen3-dev libsundials-dev libyaml-cpp-dev libcli11-dev
          nlohmann-json3-dev zlib1g-dev libboost-test-dev libnlopt-cxx-dev libceres-dev gnuplot-nox liburdfdom-dev
          libtinyxml2-dev liborocos-kdl-dev libkdl-parser-dev)  # KDL: the independent check of the URDF arms (tests/unit)
# The tests also check the SciPy peer of bench/peers (its right-hand side against the reference data).
if [ "$job" = test ]; then packages+=(python3-numpy python3-scipy python3-yaml doxygen); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
if [ "$job" = demo ]; then
  ./build/app/ilc simulate --out results/paper_2link
else
  ctest --test-dir build --output-on-failure -j "$(nproc)"
fi
