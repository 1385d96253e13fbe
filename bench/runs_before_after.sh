#!/usr/bin/env bash
# Whole `heavesim run`s (what a user runs: the pre-run, CSV and summary included) of two
# builds, alternately, the best of N of each: the shipped irregular sea with the pressure
# integral (engine only and MPTP), the same sea with the linear model, and Case 1 as
# shipped (MPTP) and with PSO-MPTP. Prints the wall times, the real-time factors and the
# ratio old / new, and the two summaries' CE, so that a speed-up shows what it changed.
# Usage: bench/runs_before_after.sh OLD_HEAVESIM NEW_HEAVESIM [N]   (N default 3)
set -euo pipefail
. "$(dirname "$0")/before_after.sh"

# run_case BIN WHICH DURATION_S SCENARIO [--set k=v ...]
run_case() {
  local bin=$1 which=$2 duration=$3 scenario=$4
  shift 4
  "$bin" run "$scenario" --set duration_s="$duration" "$@" --out "$tmp/$which" --force > /dev/null 2>&1
}

# row LABEL DURATION_S SCENARIO [--set k=v ...]
row() {
  local label=$1 duration=$2 scenario=$3
  shift 3
  best_of_both run_case "$duration" "$scenario" "$@"
  local ce_old ce_new
  ce_old=$( (grep -o '"ce_percent": *[-0-9.e+]*' "$tmp/old/summary.json" || true) | head -1 | sed 's/.*: *//')
  ce_new=$( (grep -o '"ce_percent": *[-0-9.e+]*' "$tmp/new/summary.json" || true) | head -1 | sed 's/.*: *//')
  printf '| %s | %.2f s (%.0fx) | %.2f s (%.0fx) | %.2f | %s / %s |\n' "$label" \
    "$best_old" "$(echo "$duration / $best_old" | bc -l)" "$best_new" "$(echo "$duration / $best_new" | bc -l)" \
    "$(echo "$best_old / $best_new" | bc -l)" "${ce_old:-n/a}" "${ce_new:-n/a}"
}

echo "| run | old: wall (real time) | new: wall (real time) | old / new | CE old / new, % |"
echo "|---|---|---|---|---|"
row "jonswap_hs2, pressure, engine only, 300 s" 300 scenarios/irregular/jonswap_hs2.yaml --set control.controller=none
row "jonswap_hs2, pressure, MPTP, 300 s" 300 scenarios/irregular/jonswap_hs2.yaml --set control.controller=mptp
row "jonswap_hs2, linear, MPTP, 300 s" 300 scenarios/irregular/jonswap_hs2.yaml --set control.controller=mptp --set hull.forces=linear
row "Case 1 as shipped (MPTP), 120 s" 120 scenarios/paper/case1.yaml
row "Case 1, PSO-MPTP, 120 s" 120 scenarios/paper/case1.yaml --set control.controller=pso-mptp
