#!/usr/bin/env bash
# A reproducible build: what HeaveSim installs of compiled code (the command, its render and
# import modules, the Python extension) is the same bytes from two build folders of
# different paths, configured alike (CMAKE_BUILD_TYPE=Release).
#   scripts/check_reproducible.sh BUILD_A [BUILD_B]
# BUILD_B, when not given or not yet built, is made in a temp folder of another path; under
# ccache its files are compiled afresh (CCACHE_RECACHE), so the comparison is of two real
# compilations, not of one cached object twice. .ci/run compares the release build with
# setup.py's (build-python), two compilations of their own.
set -euo pipefail
cd "$(dirname "$0")/.."
a=$(realpath "${1:?usage: check_reproducible.sh BUILD_A [BUILD_B]}")
b=${2:-}
targets=(heavesim heavesim_render_commands heavesim_import _heavesim)
if [ -z "$b" ] || [ ! -x "$b/heavesim" ]; then
  [ -n "$b" ] || { b=$(mktemp -d "${TMPDIR:-/tmp}/heavesim-repro-other-path.XXXXXX"); trap 'rm -rf "$b"' EXIT; }
  # A's compiler launcher and precompiled-header choice, so that only the path differs
  launcher=$(sed -n 's/^CMAKE_CXX_COMPILER_LAUNCHER:[A-Z]*=//p' "$a/CMakeCache.txt")
  pch=$(sed -n 's/^HEAVESIM_PCH:BOOL=//p' "$a/CMakeCache.txt")
  cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=Release -DHEAVESIM_BUILD_TESTS=OFF -DHEAVESIM_BUILD_BENCH=OFF -DHEAVESIM_PCH="${pch:-ON}" \
    ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher -DCMAKE_C_COMPILER_LAUNCHER=$launcher} > "$b/configure.log" 2>&1 ||
    { cat "$b/configure.log"; exit 1; }
  CCACHE_RECACHE=1 cmake --build "$b" -j2 --target "${targets[@]}" > "$b/build.log" 2>&1 || { tail -40 "$b/build.log"; exit 1; }
fi
b=$(realpath "$b")
status=0
for f in heavesim heavesim-render.so heavesim-import.so python/heavesim/_heavesim.cpython-*.so; do
  fa=$(ls "$a"/$f) fb=$(ls "$b"/$f)
  if cmp -s "$fa" "$fb"; then
    echo "check_reproducible: $f identical ($(stat -c %s "$fa") bytes, sha256 $(sha256sum "$fa" | cut -c1-16))"
  else
    echo "check_reproducible: $f differs between $a and $b" >&2
    status=1
  fi
done
exit $status
