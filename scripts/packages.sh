# Sourced by bootstrap.sh and figures.sh: the Debian packages the toolkit builds with, and the
# installer both use (as root; only the missing ones, quietly).
ILC_BUILD_PACKAGES=(g++ make cmake ninja-build libeigen3-dev libsundials-dev libyaml-cpp-dev libcli11-dev
                    nlohmann-json3-dev zlib1g-dev libboost-test-dev libnlopt-cxx-dev libceres-dev gnuplot-nox
                    liburdfdom-dev libtinyxml2-dev
                    liborocos-kdl-dev libkdl-parser-dev)  # KDL: the independent check of the URDF arms (tests/unit)

install_missing() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "installing: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
  fi
}
