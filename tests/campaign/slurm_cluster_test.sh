#!/usr/bin/env bash
# Starts a one-node Slurm cluster in a temp folder, runs the cluster checks against it and
# stops it again, whatever happens. Skips (exit 77) without root or Slurm's packages, except
# in CI; fails, with the daemons' log lines, where they are there and a daemon cannot start.
#   slurm_cluster_test.sh CHECK_BINARY [HEAVESIM_BINARY]
# With HEAVESIM_BINARY it also runs a 3 x 3 campaign through the cluster and checks that its
# tables are the local executor's, byte for byte.
set -euo pipefail
check=$1
heavesim=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
cluster_script=$here/../../scripts/slurm-local-cluster.sh

skip() {
  if [ "${CI:-}" = true ]; then echo "slurm_cluster_test: $* (CI must run this test)" >&2; exit 1; fi
  echo "slurm_cluster_test: skipped: $*"
  exit 77
}
[ "$(id -u)" -eq 0 ] || skip "needs root"
PATH=$PATH:/usr/sbin command -v slurmctld > /dev/null || skip "slurmctld is not installed"

# sbatch reads SBATCH_* variables as options, and a CI job that itself runs under Slurm has
# SLURM_* variables of another cluster: the test's jobs see neither.
for v in $(compgen -e); do
  case "$v" in SBATCH_* | SLURM_*) unset "$v" ;; esac
done
tmp=${TMPDIR:-/tmp}
case "$tmp" in *[[:space:]]*) tmp=/tmp ;; esac  # slurm.conf cannot hold white space
dir=$(mktemp -d "$tmp/slurm-cluster.XXXXXX")
# Stopped in every case; the folder (slurm.conf, the daemons' logs) stays only after a failure.
finish() {
  local rc=$?
  if [ "$rc" -ne 0 ]; then
    for f in "$dir"/slurmctld.log "$dir"/slurmd.log; do
      [ -f "$f" ] && { echo "--- tail of $f" >&2; tail -30 "$f" >&2; }
    done
  fi
  bash "$cluster_script" stop "$dir" || true
  [ "$rc" -ne 0 ] || rm -rf "$dir"
  exit "$rc"
}
trap finish EXIT
# The cluster needs no cgroup filesystem (scripts/slurm-local-cluster.sh); where a daemon
# still cannot start, the test fails with the daemons' own reason, in CI or not.
if ! bash "$cluster_script" start "$dir"; then
  why=$(grep -h 'error:' "$dir"/slurmd.log "$dir"/slurmctld.log 2> /dev/null | grep -v -i pmix | tail -3 || true)
  echo "slurm_cluster_test: the one-node cluster did not start: ${why:-no error line in either log}" >&2
  exit 1
fi
SLURM_CONF=$dir/slurm.conf HEAVESIM_SLURM_TEST_DIR=$dir/tests "$check"

if [ -n "$heavesim" ]; then
  # the base scenario, the campaign and its output under a folder with spaces and a quote
  work="$dir/it's a campaign"
  mkdir -p "$work"
  cp "$here/../../scenarios/paper/case1.yaml" "$here/../../scenarios/paper/common.yaml" "$work/"
  cat > "$work/campaign.yaml" << 'EOF'
name: three-by-three
base: case1.yaml
set: {duration_s: 4, control.controller: mptp}
axes:
  sea.period_s: [6, 8, 10]
  sea.amplitude_m: [0.5, 1.0, 1.5]
criteria: {residual_heave_max_m: 0.3}
limit: {hs: sea.amplitude_m, tp: sea.period_s, tolerance_m: 0.25}
EOF
  SLURM_CONF=$dir/slurm.conf "$heavesim" campaign "$work/campaign.yaml" --out "$work/slurm out" --executor slurm
  "$heavesim" campaign "$work/campaign.yaml" --out "$work/local out" --jobs 2
  for f in cells.csv limits.csv summary.json; do
    cmp "$work/slurm out/$f" "$work/local out/$f" || { echo "slurm and local $f differ" >&2; exit 1; }
  done
  [ -s "$work/slurm out/slurm/reduce.status" ] || { echo "the reduce job did not run on the cluster" >&2; exit 1; }
  # it wrote the tables there, under the lock of the campaign that submitted it (campaign/dir_lock.h)
  [ "$(cat "$work/slurm out/slurm/reduce.status")" = 0 ] ||
    { echo "the reduce job exited $(cat "$work/slurm out/slurm/reduce.status")" >&2; exit 1; }
  echo "slurm_cluster_test: the 3 x 3 campaign's tables are the same under slurm and local"
fi
