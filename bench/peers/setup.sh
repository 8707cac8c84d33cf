#!/bin/sh
# Installs what bench/peers/scipy_peer.py and check_rhs.py need: Debian bookworm's python3-scipy
# (pulls python3-numpy) and python3-yaml. Idempotent: does nothing, and prints nothing, when both
# are already installed. Run as root.
set -eu
pkgs="python3-scipy python3-yaml"
missing=""
for p in $pkgs; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done
[ -z "$missing" ] && exit 0
export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq $missing >/dev/null || {
  apt-get update -qq >/dev/null
  apt-get install -y -qq $missing >/dev/null
}
