#!/usr/bin/env bash
# WaveField::PressureAt, the hot loop of the pressure integration, before and after a
# change of src/sea: bench/support/pressure_at_timing.cc compiled against two checkouts'
# headers and their built libheavesim_sea.a, run alternately five times each; prints the
# best time of each and the ratio. The sea is deep-water and long-crested (512 components,
# the same draw for draw in both), so the two compute the same numbers (the checksums).
# Usage: bench/pressure_at_before_after.sh OLD_SRC OLD_BUILD NEW_SRC NEW_BUILD
#   e.g. bench/pressure_at_before_after.sh ../main ../main/build . build
set -euo pipefail
[ $# -eq 4 ] || { echo "usage: $0 OLD_SRC OLD_BUILD NEW_SRC NEW_BUILD" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build() {  # src build out
  g++ -std=c++20 -O3 -DNDEBUG -I"$1/src" -I/usr/include/eigen3 "$here/support/pressure_at_timing.cc" \
    "$2/libheavesim_sea.a" -lsleef -o "$3"
}
build "$1" "$2" "$tmp/old"
build "$3" "$4" "$tmp/new"
for i in 1 2 3 4 5; do
  "$tmp/old" | awk '{ print "old", $7, $NF }'
  "$tmp/new" | awk '{ print "new", $7, $NF }'
done | awk '{ if (!($1 in best) || $2 < best[$1]) best[$1] = $2; sum[$1] = $3 }
  END { printf "old %.1f us, new %.1f us per call (best of 5 x 7 x 200); ratio new / old %.3f; checksums %s %s\n",
        best["old"], best["new"], best["new"] / best["old"], sum["old"], sum["new"] }'
