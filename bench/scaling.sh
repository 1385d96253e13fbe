#!/usr/bin/env bash
# Scaling of a whole `heavesim run` (the command a user runs: process start, model compile,
# pre-run where there is one, CSV and summary written) against duration, wave components,
# directions, hull panels and physics rate, one run after the other. Prints wall time, the
# real-time factor, the cost per simulated second against the first row of each table, and
# the peak RSS. Each row is the faster of two runs, so that a configuration's first run,
# which may fill the strip theory's disk cache (a new hull mesh), and the machine's noise
# weigh less. Usage: bench/scaling.sh [BUILD_DIR]  (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build}/heavesim"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# run LABEL DURATION_S SCENARIO [--set k=v ...]: one row
first_cost=""
run() {
  local label=$1 duration=$2 scenario=$3
  shift 3
  local t0 t1 rss wall="" w
  for _ in 1 2; do
    t0=$(date +%s.%N)
    rss=$(/usr/bin/time -f "%M" "$bin" run "$scenario" --set duration_s="$duration" "$@" \
            --out "$out/run" --force 2>&1 >/dev/null | tail -1)
    t1=$(date +%s.%N)
    w=$(echo "$t1 - $t0" | bc -l)
    if [ -z "$wall" ] || [ "$(echo "$w < $wall" | bc -l)" = 1 ]; then wall=$w; fi
  done
  local cost; cost=$(echo "$wall / $duration" | bc -l)
  [ -z "$first_cost" ] && first_cost=$cost
  printf "| %s | %.2f s | %.0fx | %.2f | %.0f MiB |\n" "$label" "$wall" "$(echo "$duration / $wall" | bc -l)" \
    "$(echo "$cost / $first_cost" | bc -l)" "$(echo "$rss / 1024" | bc -l)"
}
header() {
  first_cost=""
  printf "\n%s\n\n| %s | wall | real time | cost per simulated s, against the first row | peak RSS |\n|---|---|---|---|---|\n" "$1" "$2"
}

case1=scenarios/paper/case1.yaml
jonswap=scenarios/irregular/jonswap_hs2.yaml
"$bin" run "$case1" --set duration_s=1 --out "$out/warm" --force >/dev/null 2>&1  # the strip theory's disk cache

header "Duration: Case 1 as shipped (MPTP with the oracle's pre-run, pressure + strip theory)" "duration"
for d in 60 120 240 480; do run "$d s" "$d" "$case1"; done

header "Wave components: jonswap_hs2 engine-only, 8 directions, hull.forces pressure, 60 s" "components x directions"
for c in 8 16 32 64; do run "$c x 8" 60 "$jonswap" --set sea.components=$c; done

header "Directions: jonswap_hs2 engine-only, 64 components, hull.forces pressure, 60 s" "components x directions"
run "64 x 1 (long-crested)" 60 "$jonswap" --set sea.directions=1 --set sea.spreading_s=0
for n in 2 4 8; do run "64 x $n" 60 "$jonswap" --set sea.directions=$n; done

header "Wave components with the linear model: jonswap_hs2 engine-only, hull.forces linear, 300 s" "components x directions"
for c in 16 64 256; do run "$c x 8" 300 "$jonswap" --set hull.forces=linear --set sea.components=$c; done

header "Hull panels: Case 1 engine-only (control.controller none), pressure + strip theory, 120 s" "hull.panel_size_m (box triangles)"
for p in "4 (272)" "2 (976)" "1 (3680)" "0.5 (14720)"; do
  run "$p" 120 "$case1" --set control.controller=none --set hull.panel_size_m="${p%% *}"
done

header "Physics rate: Case 1 as shipped (MPTP), 60 s" "physics.rate_Hz"
for r in 500 1000 2000 4000; do run "$r Hz" 60 "$case1" --set physics.rate_Hz=$r; done
