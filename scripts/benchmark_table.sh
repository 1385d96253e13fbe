#!/bin/sh
# The README's irregular-sea benchmark table: every case of scenarios/benchmark/ with every
# built-in controller at its tuned gains (scenarios/benchmark/tuned/), on held-out seeds.
#
#   scripts/benchmark_table.sh [--out DIR] [--jobs N] [--seeds a..b] [--heavesim PATH]
#
# Defaults: --out runs/benchmark, --jobs 2, --seeds 11..20, the build's heavesim. Writes
# DIR/table.json and DIR/table.md (heavesim compare --seeds) and DIR/readme_table.md
# (scripts/benchmark_table.py), and prints the latter. The runs are deterministic, so the same
# build gives the same table whatever --jobs. Exit codes are compare's: 2 for a bad argument or
# scenario, 3 when a run failed numerically (its seed is then listed in table.md).
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
out=runs/benchmark
jobs=2
seeds=11..20
heavesim=$root/build/heavesim
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --heavesim) heavesim=$2; shift 2 ;;
    *) echo "benchmark_table.sh: unknown argument '$1' (--out DIR, --jobs N, --seeds a..b, --heavesim PATH)" >&2
       exit 2 ;;
  esac
done

suite=$root/scenarios/benchmark
controllers=pi,adrc,mptp,pso-mptp,mpc
# each controller reads only its own section, so every fragment's gains go to one compare;
# pso-mptp reads control.mptp, so it runs with mptp's tuned weight
sets=
for c in pi adrc mptp mpc; do
  fragment=$suite/tuned/$c.yaml
  use=$(grep '^# use:' "$fragment" | grep -o -- '--set [^ ]*' || true)
  if [ -z "$use" ]; then
    echo "benchmark_table.sh: $fragment: no '# use:' line with --set (write it with heavesim tune)" >&2
    exit 2
  fi
  sets="$sets $use"
done

# the cases in a fixed order (the C locale's), common.yaml and the fragments left out
cases=$(LC_ALL=C ls "$suite"/*_d*.yaml)

# shellcheck disable=SC2086 # the --set pairs and the case paths are words on purpose
"$heavesim" compare $cases --controllers $controllers --seeds "$seeds" --jobs "$jobs" $sets \
    --out "$out" --force
/usr/bin/python3 "$root/scripts/benchmark_table.py" "$out/table.json" --controllers $controllers \
    > "$out/readme_table.md"
cat "$out/readme_table.md"
