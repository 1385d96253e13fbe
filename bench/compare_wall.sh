#!/usr/bin/env bash
# Wall time of `heavesim compare` on the paper's 8 cases x 4 controllers, for one binary
# or for two one after the other (e.g. a build of an older commit against this one), with
# the ratio. Usage: bench/compare_wall.sh [OLD_HEAVESIM] [NEW_HEAVESIM]  (default: build/heavesim)
set -euo pipefail
cd "$(dirname "$0")/.."
binaries=("$@")
[ ${#binaries[@]} -gt 0 ] || binaries=(build/heavesim)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
walls=()
for i in "${!binaries[@]}"; do
  start=$(date +%s.%N)
  "${binaries[$i]}" compare scenarios/paper/case*.yaml --jobs 2 --out "$tmp/$i" > /dev/null
  end=$(date +%s.%N)
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  walls+=("$wall")
  printf '%s: 32 runs in %.2f s wall\n' "${binaries[$i]}" "$wall"
done
if [ ${#walls[@]} -eq 2 ]; then
  awk -v a="${walls[0]}" -v b="${walls[1]}" 'BEGIN { printf "ratio second / first: %.2f\n", b / a }'
fi
