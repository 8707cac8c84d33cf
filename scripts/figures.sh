#!/usr/bin/env bash
# Remakes the figures that README.md and docs/ show, from the code in this tree:
#   bash scripts/figures.sh [all]             # both figures below
#   bash scripts/figures.sh puma560_tuning    # docs/puma560_tuning.png: ilc tune on the     
#                                             #   PUMA 560 (7 to 16 min on 2 cores), whose compare.png it is
#   bash scripts/figures.sh verify_report     # docs/verify_report.png: ilc verify --draws 8 on the paper
#                                             #   scenario, a headless Chromium screenshot of its report.html
# On a fresh Debian bookworm machine (as root) it installs the missing packages and builds
# build/app/ilc as scripts/bootstrap.sh does. The runs go to results/figures/; each figure is
# written to a temporary name beside its docs/ path and moved into place.
set -euo pipefail
cd "$(dirname "$0")/.."
job="${1:-all}"
case "$job" in all | puma560_tuning | verify_report) ;;
  *) echo "usage: $0 [all|puma560_tuning|verify_report]" >&2; exit 2 ;; esac

packages=(gnuplot-nox fonts-dejavu-core)  # ilc's PNG and SVG plots, and their fonts
if [ "$job" != puma560_tuning ]; then packages+=(chromium-headless-shell); fi  # the report.html screenshot
source scripts/packages.sh
if [ ! -x build/app/ilc ]; then packages+=("${ILC_BUILD_PACKAGES[@]}"); fi  # to build the toolkit
install_missing "${packages[@]}"

if [ ! -x build/app/ilc ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j "$(nproc)"
fi

ilc=build/app/ilc
scratch=results/figures
mkdir -p "$scratch"
tmp=""
trap '[ -z "$tmp" ] || rm -f "$tmp"' EXIT
summary=()

exec 3>&2  # the script's own messages, when a command's stderr goes to a log
# Prints a command, runs it and prints how long it took. Exit codes in $ok (default 0) count as success.
run() {
  local a shown=() plain='^[A-Za-z0-9_./=:,+@%-]+$'
  for a; do  # as it would be typed: double quotes where needed, backslashes only if those cannot do
    if [[ $a =~ $plain ]]; then shown+=("$a")
    elif [[ $a != *[\"\$\`\\]* ]]; then shown+=("\"$a\"")
    else shown+=("$(printf %q "$a")"); fi
  done
  echo "+ ${shown[*]}"
  local rc=0 t0=$SECONDS
  "$@" || rc=$?
  [[ " ${ok:-0} " == *" $rc "* ]] || { echo "figures.sh: exit code $rc from: $*" >&3; exit 1; }
  echo "  ($((SECONDS - t0)) s)"
}

# A temporary name in the folder of $1, for the figure to be moved there.
temp_beside() { mktemp "$(dirname "$1")/.$(basename "$1" .png).XXXXXX.png"; }

finish() {  # finish FIGURE START: move the temporary file into place and report the time taken
  [ -s "$tmp" ] || { echo "figures.sh: no image was written for $1" >&2; exit 1; }
  run mv -f "$tmp" "$1"
  tmp=""
  local took=$((SECONDS - $2))
  summary+=("$1: ${took} s, $(stat -c %s "$1") bytes")
  echo "== $1 done in ${took} s"
}

puma560_tuning() {
  local fig=docs/puma560_tuning.png start=$SECONDS
  echo "== $fig (docs/guide/tune-a-new-arm.md)"
  # The tuning writes compare.png: the paper's gains against the tuned ones on the first
  # held-out draw, both of the error-tracking scheme.
  # ilc tune refuses to replace an earlier tuning (it offers --resume): start afresh from this code.
  run rm -rf "$scratch/puma560_tune"
  run nice -n 10 "$ilc" tune examples/puma560/scenario.yaml --out "$scratch/puma560_tune"
  tmp=$(temp_beside "$fig")
  run cp "$scratch/puma560_tune/compare.png" "$tmp"
  finish "$fig" "$start"
}

verify_report() {
  local fig=docs/verify_report.png start=$SECONDS
  echo "== $fig (docs/guide/verify.md)"
  # Exit code 1: some claims are violated, which the report shows.
  ok="0 1" run nice -n 10 "$ilc" verify --draws 8 --out "$scratch/paper_2link_verify"
  tmp=$(temp_beside "$fig")
  # The top of the page (the claims and the table over the draws), 1200 px wide.
  run chromium-headless-shell --no-sandbox --disable-gpu --hide-scrollbars --window-size=1200,1560 \
    --screenshot="$tmp" "file://$PWD/$scratch/paper_2link_verify/report.html" 2> "$scratch/chromium.log"
  echo "  (the browser's messages: $scratch/chromium.log)"
  finish "$fig" "$start"
}

case "$job" in
  all) puma560_tuning; verify_report ;;
  *) "$job" ;;
esac
printf '%s\n' "${summary[@]}"
