#!/usr/bin/env bash
# The Python package as a user installs it (docs/install.md), with Debian's tools only and
# no package index: `pip install --no-build-isolation --no-index .` into a venv made with
# --system-site-packages, and `python3 -m build --no-isolation --wheel` installed into
# another; in each, from a folder outside the sources, heavesim.data_path(), the
# package's own program (heavesim/_install/bin/heavesim, and the `heavesim` command pip
# puts on the venv's PATH), a run and heavesim.campaign().
#   scripts/test_python_package.sh
# Needs python3-venv, python3-setuptools, python3-build, python3-wheel (setup.sh --tests).
# HEAVESIM_CMAKE_BUILD_DIR and HEAVESIM_CMAKE_ARGS reach setup.py's CMake build.
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir=$PWD
py=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/heavesim-pypkg.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "test_python_package: $*" >&2; exit 1; }
export HEAVESIM_CACHE_DIR=off PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1
unset HEAVESIM_MODULE_DIR HEAVESIM_DATA_DIR HEAVESIM_EXE PYTHONPATH

# what an installed package must do, run by the venv's interpreter outside the sources
check_venv() {
  local venv=$1 label=$2
  (cd "$work" && "$venv/bin/python" - "$venv" "$work" "$source_dir" <<'PY') || fail "$label: the installed package failed"
import os, subprocess, sys
venv, work, source_dir = sys.argv[1:4]
import heavesim
package = os.path.dirname(heavesim.__file__)
assert package.startswith(venv) and not package.startswith(source_dir), package
default = heavesim.data_path("scenarios", "default.yaml")
assert default.startswith(package), default
exe = heavesim.cli_path()
assert exe == os.path.join(package, "_install", "bin", "heavesim"), exe
for line in subprocess.run(["strings", "-a", exe], capture_output=True, text=True, check=True).stdout.splitlines():
    assert source_dir not in line, f"{exe} embeds {line}"
# the command pip put on the venv's PATH runs the package's program
out = subprocess.run([os.path.join(venv, "bin", "heavesim"), "--version"], capture_output=True, text=True)
assert out.returncode == 0 and out.stdout.strip(), out
model = heavesim.Model.from_yaml(default, overrides={"duration_s": 1})
columns = heavesim.run(model)
assert len(columns["time_s"]) > 0
# a campaign whose base is the shipped scenario, run by the package's program
campaign = os.path.join(work, "campaign-" + os.path.basename(venv) + ".yaml")
with open(campaign, "w", encoding="utf-8") as f:
    f.write(f"base: {default}\nset: {{duration_s: 2}}\naxes:\n  sea.amplitude_m: [0.5, 1.0]\n"
            "criteria: {residual_heave_max_m: 0.3}\n")
result = heavesim.campaign(campaign, campaign[:-5], jobs=2)
assert result["exit_code"] == 0, result
print("ok:", package)
PY
}

t0=$SECONDS
$py -m venv --system-site-packages "$work/venv-pip"
"$work/venv-pip/bin/pip" install -q --no-build-isolation --no-index "$source_dir" > "$work/pip.log" 2>&1 ||
  { tail -40 "$work/pip.log"; fail "pip install --no-build-isolation . failed"; }
check_venv "$work/venv-pip" "pip install"
echo "test_python_package: pip install --no-build-isolation . and its checks in $((SECONDS - t0)) s"

t0=$SECONDS
$py -m build --no-isolation --wheel --outdir "$work/dist" "$source_dir" > "$work/build.log" 2>&1 ||
  { tail -40 "$work/build.log"; fail "python3 -m build --no-isolation --wheel failed"; }
wheel=$(ls "$work"/dist/heavesim-*.whl)
$py -m zipfile -l "$wheel" | awk 'NR > 1 {print $1}' > "$work/wheel-files.txt"
for f in heavesim/_install/bin/heavesim heavesim/_install/lib/heavesim/heavesim-render.so \
         heavesim/_install/lib/heavesim/heavesim-import.so heavesim/_install/share/heavesim/scenarios/default.yaml \
         heavesim/_install/share/heavesim/assets/crane/boom.obj heavesim/_layout.py heavesim/_paths.py; do
  grep -qx "$f" "$work/wheel-files.txt" || fail "the wheel has no $f"
done
grep -q '^heavesim/_heavesim\.cpython-.*\.so$' "$work/wheel-files.txt" || fail "the wheel has no extension"
$py -m venv --system-site-packages "$work/venv-wheel"
"$work/venv-wheel/bin/pip" install -q --no-index "$wheel" > "$work/pip-wheel.log" 2>&1 ||
  { tail -20 "$work/pip-wheel.log"; fail "pip install of the wheel failed"; }
check_venv "$work/venv-wheel" "the wheel"
echo "test_python_package: $(basename "$wheel") ($(du -k "$wheel" | cut -f1) KiB) built, installed and checked in $((SECONDS - t0)) s"
