#!/usr/bin/env bash
# Builds the libFuzzer targets and runs the scenario loader's for SECONDS (default 60),
# seeded with every file under scenarios/ and tests/bad_scenarios/, copied into a fresh
# corpus folder; then the plugin table and checkpoint targets, SECONDS each, from empty
# corpus folders. Exits non-zero when the fuzzer finds a crash, a leak, undefined
# behaviour, a timeout or an out-of-memory input; the input is left as
# $BUILD/artifacts/crash-* (or leak-, timeout-, oom-) for `scenario_fuzzer FILE` to replay.
#
#   tests/fuzz/run_fuzz.sh [SECONDS]
#   env: BUILD (default build-fuzz), JOBS (parallel fuzzing processes, default 1),
#        CXX (default clang++), FUZZ_ARGS (extra libFuzzer flags)
set -euo pipefail

seconds="${1:-60}"
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${BUILD:-$root/build-fuzz}"
jobs="${JOBS:-1}"

cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" >/dev/null
cmake --build "$build" -j2

# a fresh corpus each run: the seeds plus what this run finds
corpus="$build/corpus-run"
rm -rf "$corpus" "$build/artifacts"
mkdir -p "$corpus" "$build/artifacts"
n=0
while IFS= read -r -d '' f; do
  n=$((n + 1))
  cp "$f" "$corpus/seed-$n-$(basename "$f")"
done < <(find "$root/scenarios" "$root/tests/bad_scenarios" -type f -print0 2>/dev/null)
echo "run_fuzz.sh: $n seed files, $seconds s, $jobs job(s)"

cd "$root"
# several jobs: libFuzzer's fork mode, the processes sharing the corpus folder
parallel=()
if [ "$jobs" -gt 1 ]; then parallel=(-fork="$jobs" -ignore_crashes=0); fi
status=0
# shellcheck disable=SC2086  # FUZZ_ARGS is a list of flags
"$build/scenario_fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
  -rss_limit_mb=2048 -print_final_stats=1 -dict="$root/tests/fuzz/scenario.dict" \
  -artifact_prefix="$build/artifacts/" "${parallel[@]}" \
  ${FUZZ_ARGS:-} "$corpus" || status=$?

# the plugin table and checkpoint targets: no seeds, each its own fresh corpus
for target in plugin_table_fuzzer checkpoint_fuzzer; do
  rm -rf "$build/corpus-$target" && mkdir -p "$build/corpus-$target"
  # shellcheck disable=SC2086
  "$build/$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/" "${parallel[@]}" \
    ${FUZZ_ARGS:-} "$build/corpus-$target" || status=$?
done

found=$(find "$build/artifacts" -type f | wc -l)
if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
  echo "run_fuzz.sh: the fuzzer failed (exit $status); inputs in $build/artifacts:" >&2
  ls -l "$build/artifacts" >&2
  exit 1
fi
echo "run_fuzz.sh: no crash in $seconds s; corpus now $(find "$corpus" -type f | wc -l) files"
