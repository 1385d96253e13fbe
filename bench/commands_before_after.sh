#!/usr/bin/env bash
# Short whole commands, where what a command costs before its work starts shows: two builds,
# alternately, the best of N of each (`--help`, `validate`, 60 s runs of Case 1 with each
# closed loop issue 10 measures, and a small campaign whose every case is a process of its own).
# Usage: bench/commands_before_after.sh OLD_HEAVESIM NEW_HEAVESIM [N]   (N default 3)
set -euo pipefail
. "$(dirname "$0")/before_after.sh"

# command BIN WHICH ARGS...: the args with OUT replaced by a scratch directory of the build
command_of() {
  local bin=$1 which=$2
  shift 2
  rm -rf "$tmp/$which"
  "$bin" "${@//OUT/$tmp/$which}" > /dev/null 2>&1
}

# row LABEL SIMULATED_S ARGS...: SIMULATED_S 0 prints no real-time factor
row() {
  local label=$1 sim=$2
  shift 2
  best_of_both command_of "$@"
  if [ "$sim" = 0 ]; then
    printf '| %s | %.3f s | %.3f s | %.2f |\n' "$label" "$best_old" "$best_new" "$(echo "$best_old / $best_new" | bc -l)"
  else
    printf '| %s | %.3f s (%.0fx) | %.3f s (%.0fx) | %.2f |\n' "$label" "$best_old" "$(echo "$sim / $best_old" | bc -l)" \
      "$best_new" "$(echo "$sim / $best_new" | bc -l)" "$(echo "$best_old / $best_new" | bc -l)"
  fi
}

# a campaign of 24 cases of 20 s (lift25's sea, two controllers, a 3 x 2 x 2 grid, no search)
cat > "$tmp/small.campaign.yaml" <<YAML
name: small
base: $PWD/scenarios/campaigns/lift25.yaml
set: {duration_s: 20}
axes:
  control.controller: [none, mptp]
  sea.heading_deg: [0, 45, 90]
  sea.tp_s: [6, 8]
  sea.hs_m: [1, 2]
steepness: none
criteria:
  daf_max: 1.3
YAML

echo "| command | old: wall (real time) | new: wall (real time) | old / new |"
echo "|---|---|---|---|"
row "heavesim --help" 0 --help
row "validate paper/case1.yaml" 0 validate scenarios/paper/case1.yaml
row "run paper/case1.yaml, engine only, 60 s" 60 run scenarios/paper/case1.yaml --set duration_s=60 \
  --set control.controller=none --out OUT
row "run paper/case1.yaml (MPTP, oracle), 60 s" 60 run scenarios/paper/case1.yaml --set duration_s=60 --out OUT
row "run paper/case1.yaml, mpc (oracle, passive record), 60 s" 60 run scenarios/paper/case1.yaml --set duration_s=60 \
  --set control.controller=mpc --out OUT
row "run paper-faithful/case1.yaml, mpc, ar, 60 s" 60 run scenarios/paper-faithful/case1.yaml \
  --set control.controller=mpc --set predict.mode=ar --out OUT
row "run paper-faithful/case1.yaml, mpc, combined, 60 s" 60 run scenarios/paper-faithful/case1.yaml \
  --set control.controller=mpc --set predict.mode=combined --out OUT
row "run paper-faithful/case1.yaml, mpc (oracle, two closed-loop passes), 60 s" 60 run \
  scenarios/paper-faithful/case1.yaml --set control.controller=mpc --out OUT
row "campaign of 24 cases x 20 s, --jobs 2" 480 campaign "$tmp/small.campaign.yaml" --out OUT --jobs 2
