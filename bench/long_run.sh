#!/usr/bin/env bash
# Long runs (issue 5): a short-crested JONSWAP sea for 10 and 60 simulated minutes;
# prints peak RSS (flat if output is streamed), hull drift (bounded by the mooring) and
# the real-time factor. Usage: bash bench/long_run.sh [BUILD_DIR] [--set k=v]...
# (e.g. --set sea.directions=1 --set sea.spreading_s=0 for a long-crested sea, 8x cheaper)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for minutes in 10 60; do
  "$build/heavesim" run scenarios/irregular/jonswap_hs2.yaml --set duration_s=$((minutes * 60)) \
    "$@" --out "$out/$minutes" --force > /dev/null 2>&1
  python3 - "$out/$minutes/summary.json" "$minutes" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
t = s["timing"]
print(f"{sys.argv[2]:>3} min: status {s['status']}, steps {s['steps']}, peak RSS {t['peak_rss_kB'] / 1024:.1f} MiB, "
      f"hull drift max {s['hull_drift_max_m']:.2f} m, {t['wall_time_s']:.0f} s wall, {t['real_time_factor']:.0f}x real time, "
      f"timeseries {s['output_rows']} rows")
PY
done
