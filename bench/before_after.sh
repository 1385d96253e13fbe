# Sourced by runs_before_after.sh and renders_before_after.sh: their arguments
# (OLD_HEAVESIM NEW_HEAVESIM [N]), a scratch directory, and the best wall time of N runs
# of the two builds taken alternately, so that a drift of the machine hits both alike.
[ $# -ge 2 ] || { echo "usage: $0 OLD_HEAVESIM NEW_HEAVESIM [N]" >&2; exit 2; }
cd "$(dirname "$0")/.."
old=$1 new=$2 n=${3:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# best_of_both FUNCTION ARGS...: calls `FUNCTION BIN WHICH ARGS...` (WHICH old or new) n
# times for each build and sets best_old and best_new to the shortest wall times, s
best_of_both() {
  local fn=$1
  shift
  best_old="" best_new=""
  local which bin t0 t1 w
  for _ in $(seq "$n"); do
    for which in old new; do
      bin=$old; [ "$which" = new ] && bin=$new
      t0=$(date +%s.%N)
      "$fn" "$bin" "$which" "$@"
      t1=$(date +%s.%N)
      w=$(echo "$t1 - $t0" | bc -l)
      if [ "$which" = old ]; then
        if [ -z "$best_old" ] || [ "$(echo "$w < $best_old" | bc -l)" = 1 ]; then best_old=$w; fi
      else
        if [ -z "$best_new" ] || [ "$(echo "$w < $best_new" | bc -l)" = 1 ]; then best_new=$w; fi
      fi
    done
  done
}
