#!/usr/bin/env bash
# Installs HeaveSim's Debian 12 packages (once; no prompt) and builds into build/ (Release).
#   bash scripts/setup.sh           what running needs: the libraries, the compiler, the
#                                   Python module's; builds the command, its modules and
#                                   the Python package (no tests, no benchmarks)
#   bash scripts/setup.sh --tests   adds what the tests and benchmarks need (GoogleTest,
#                                   Google Benchmark, pytest, the Slurm daemons, clang for
#                                   the sanitizer builds, MuJoCo for the peer benchmark,
#                                   debootstrap and Python's build tools for the install
#                                   tests) and builds everything
# Safe to run again: installed packages are skipped and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."

tests=OFF
case "${1:-}" in
  "") ;;
  --tests) tests=ON ;;
  *) echo "usage: bash scripts/setup.sh [--tests]" >&2; exit 2 ;;
esac

run_packages=(
  build-essential cmake pkg-config
  libbullet-dev libbullet-extras-dev libeigen3-dev libassimp-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev nettle-dev libboost-dev libhdf5-dev libsleef-dev libpng-dev libosmesa6-dev libavcodec-dev libavformat-dev libswscale-dev
  gnuplot-nox
  python3-dev pybind11-dev python3-pybind11 python3-numpy
)
# node and npm bundle the report page (report/, docs/report.md); a node that is already
# there (with its own npm) is used as it is, not replaced by Debian's
command -v node > /dev/null || run_packages+=(nodejs)
command -v npm > /dev/null || run_packages+=(npm)
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev python3-pytest python3-pandas python3-matplotlib ffmpeg
  clang libclang-rt-14-dev libmujoco-dev
  slurmctld slurmd slurm-client
  debootstrap python3-venv python3-setuptools python3-build python3-wheel
  chromium
)
packages=("${run_packages[@]}")
[ "$tests" = ON ] && packages+=("${test_packages[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# three.js and esbuild at the versions report/package-lock.json pins, when they change
if [ ! -f report/node_modules/.package-lock.json ] || [ report/package-lock.json -nt report/node_modules/.package-lock.json ]; then
  echo "setup: npm ci in report/"
  (cd report && npm ci --no-audit --no-fund --loglevel=error)
fi

jobs=$(nproc 2>/dev/null || echo 2)
mkdir -p build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHEAVESIM_BUILD_TESTS="$tests" -DHEAVESIM_BUILD_BENCH="$tests" \
  > build/configure.log 2>&1 || { cat build/configure.log; exit 1; }
cmake --build build -j"$jobs"
