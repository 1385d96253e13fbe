#!/usr/bin/env bash
# Builds every libFuzzer target of tests/fuzz/ (one per tests/fuzz/NAME_fuzzer.cc, the
# program build-fuzz/NAME_fuzzer) and runs each for its share of SECONDS (default 60),
# one after the other. Each target NAME reads, when they are there:
#   tests/fuzz/NAME.dict    its libFuzzer dictionary
#   tests/fuzz/NAME.seeds   the files and folders (relative to the repository, one a line,
#                           # comments) whose files seed its corpus
#   tests/fuzz/NAME.flags   more libFuzzer flags (one line; the last flag given wins, so
#                           they override the defaults below)
# Its corpus is fresh each run: the seeds copied into $BUILD/corpus-NAME, plus what the run
# finds. Exits non-zero when a target finds a crash, a leak, undefined behaviour, a timeout
# or an out-of-memory input (left as $BUILD/artifacts/NAME/crash-* or leak-, timeout-,
# oom-, for `build-fuzz/NAME_fuzzer FILE` to replay), or when a NAME_fuzzer.cc has no
# program (tests/fuzz/CMakeLists.txt does not build it).
#
#   tests/fuzz/run_fuzz.sh [SECONDS]
#   env: BUILD (default build-fuzz), JOBS (parallel fuzzing processes per target, default
#        1), CXX (default clang++), FUZZ_ARGS (extra libFuzzer flags for every target),
#        FUZZ_TARGETS (names to run, e.g. "scenario checkpoint"; default all)
set -euo pipefail

seconds="${1:-60}"
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${BUILD:-$root/build-fuzz}"
jobs="${JOBS:-1}"

cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" >/dev/null
cmake --build "$build" -j2

names=()
if [ -n "${FUZZ_TARGETS:-}" ]; then
  read -r -a names <<< "$FUZZ_TARGETS"
else
  for f in "$root"/tests/fuzz/*_fuzzer.cc; do
    [ -e "$f" ] || continue
    n=$(basename "$f" .cc)
    names+=("${n%_fuzzer}")
  done
fi
[ ${#names[@]} -gt 0 ] || { echo "run_fuzz.sh: no tests/fuzz/*_fuzzer.cc" >&2; exit 1; }
for name in "${names[@]}"; do
  [ -x "$build/${name}_fuzzer" ] || {
    echo "run_fuzz.sh: tests/fuzz/${name}_fuzzer.cc has no program $build/${name}_fuzzer (add it to tests/fuzz/CMakeLists.txt)" >&2
    exit 1
  }
done
share=$((seconds / ${#names[@]}))
[ "$share" -ge 1 ] || share=1
echo "run_fuzz.sh: ${#names[@]} target(s) (${names[*]}), $share s each of $seconds s, $jobs job(s)"

cd "$root"
rm -rf "$build/artifacts"
failed=()
for name in "${names[@]}"; do
  corpus="$build/corpus-$name"
  artifacts="$build/artifacts/$name"
  rm -rf "$corpus"
  mkdir -p "$corpus" "$artifacts"
  n=0
  if [ -f "tests/fuzz/$name.seeds" ]; then
    while IFS= read -r line; do
      line="${line%%#*}"
      line="$(echo "$line" | xargs)"  # trims the white space around a path
      [ -n "$line" ] || continue
      [ -e "$root/$line" ] || { echo "run_fuzz.sh: tests/fuzz/$name.seeds: no such path: $line" >&2; exit 1; }
      while IFS= read -r -d '' f; do
        n=$((n + 1))
        cp "$f" "$corpus/seed-$n-$(basename "$f")"
      done < <(find "$root/$line" -type f -print0)
    done < "tests/fuzz/$name.seeds"
  fi
  dict=()
  [ -f "tests/fuzz/$name.dict" ] && dict=(-dict="$root/tests/fuzz/$name.dict")
  flags=""
  [ -f "tests/fuzz/$name.flags" ] && flags="$(head -1 "tests/fuzz/$name.flags")"
  # several jobs: libFuzzer's fork mode, the processes sharing the corpus folder
  parallel=()
  if [ "$jobs" -gt 1 ]; then parallel=(-fork="$jobs" -ignore_crashes=0); fi
  echo "== run_fuzz.sh: $name: $n seed files, $share s ($(date -u +%H:%M:%S))"
  status=0
  # shellcheck disable=SC2086  # NAME.flags and FUZZ_ARGS are lists of flags
  "$build/${name}_fuzzer" -max_total_time="$share" -max_len=4096 -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
    -artifact_prefix="$artifacts/" "${parallel[@]}" $flags \
    ${FUZZ_ARGS:-} "$corpus" || status=$?
  found=$(find "$artifacts" -type f | wc -l)
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    echo "run_fuzz.sh: $name failed (exit $status); inputs in $artifacts:" >&2
    ls -l "$artifacts" >&2
    failed+=("$name")
  else
    echo "run_fuzz.sh: $name: no crash in $share s; corpus now $(find "$corpus" -type f | wc -l) files"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run_fuzz.sh: failed: ${failed[*]}" >&2
  exit 1
fi
echo "run_fuzz.sh: every target ran its $share s without a finding"
