#!/usr/bin/env bash
# The whole Case 1 closed loop (`heavesim run scenarios/paper/case1.yaml`, MPTP) with the
# drive's reference electrical step and the precomputed one at two sub-steps per PWM period,
# and the precomputed one at one sub-step per PWM period (the default since 2026-12-22):
# the real-time factor summary.json records (timing block: the whole command, the passive
# pre-run included) and the process's CPU time (user + sys, from
# /usr/bin/time: steadier than the wall clock when other jobs share the cores), best of
# REPEATS runs each, interleaved so that a slow spell of the machine hits every variant
# alike; then the ratios and the CE and peak |i|, |u| against the reference.
# docs/benchmarks.md records a run.
# Usage: bench/drive_step_case1.sh [HEAVESIM] [DURATION_S] [REPEATS]  (default: build/heavesim 60 3)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/heavesim}
duration=${2:-60}
repeats=${3:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
names=(closed_form_2_substeps precomputed_2_substeps precomputed_1_substep)
sets=("drive.electrical_step=closed_form --set drive.current_loop.substeps_per_period=2"
      "drive.electrical_step=precomputed --set drive.current_loop.substeps_per_period=2"
      "drive.electrical_step=precomputed --set drive.current_loop.substeps_per_period=1")
for r in $(seq "$repeats"); do
  for i in "${!names[@]}"; do
    # shellcheck disable=SC2086  # each variant is two --set options
    /usr/bin/time -f "%U %S" -o "$tmp/${names[$i]}_$r.cpu" \
      "$bin" run scenarios/paper/case1.yaml --set duration_s="$duration" --set ${sets[$i]} \
      --out "$tmp/${names[$i]}_$r" > /dev/null 2> "$tmp/stderr" || { cat "$tmp/stderr"; exit 1; }
  done
done
/usr/bin/python3 - "$tmp" "$repeats" "$duration" "${names[@]}" <<'EOF'
import json, sys
tmp, repeats, duration, names = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
best, cpu, comp = {}, {}, {}
for n in names:
    runs = [json.load(open(f"{tmp}/{n}_{r}/summary.json")) for r in range(1, repeats + 1)]
    best[n] = max(j["timing"]["real_time_factor"] for j in runs)
    cpu[n] = min(sum(map(float, open(f"{tmp}/{n}_{r}.cpu").read().split())) for r in range(1, repeats + 1))
    comp[n] = runs[0]["compensation"]
ref = names[0]
def rel(n, *key):
    a, b = comp[n], comp[ref]
    for k in key: a, b = a[k], b[k]
    return (a - b) / b
print(f"Case 1 as shipped (MPTP), {duration} s; best of {repeats}; ratios to {ref}")
for n in names:
    print(f"{n:22s} real-time factor {best[n]:4.0f} ({best[n] / best[ref]:.2f} x)  "
          f"CPU {cpu[n]:.3f} s ({cpu[n] / cpu[ref]:.2f} x)")
for n in names:
    print(f"{n:22s} CE {comp[n]['ce_percent']:.4f} % ({rel(n, 'ce_percent'):+.1e})  "
          f"peak |i| {comp[n]['drive']['peak_current_A']:.3f} A ({rel(n, 'drive', 'peak_current_A'):+.1e})  "
          f"peak |u| {comp[n]['drive']['peak_voltage_V']:.2f} V ({rel(n, 'drive', 'peak_voltage_V'):+.1e})")
EOF
