#!/usr/bin/env bash
# cmake --install of a build (cmake/install.cmake), checked as a user meets it: the layout,
# no path of the build or the sources in any installed file, the tree moved elsewhere and
# run from there (the command, its render and import modules, the assets, the Python
# package, campaign() and data_path()), and a winch plugin built against the installed
# CMake package (find_package(HeaveSim), HeaveSim::plugin_abi) and run.
#   tests/install/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1")
source=$(realpath "$2")
work=$(mktemp -d "${TMPDIR:-/tmp}/heavesim-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; exit 1; }
pydir=lib/python3/dist-packages
for f in bin/heavesim lib/heavesim/heavesim-render.so lib/heavesim/heavesim-import.so \
         include/heavesim/winch_plugin.h lib/cmake/HeaveSim/HeaveSimConfig.cmake \
         lib/cmake/HeaveSim/HeaveSimConfigVersion.cmake lib/cmake/HeaveSim/HeaveSimTargets.cmake \
         share/heavesim/scenarios/default.yaml share/heavesim/scenarios/README.md \
         share/heavesim/assets/crane/boom.obj share/heavesim/examples/plugin/CMakeLists.txt \
         share/heavesim/examples/python/python_controller.py share/man/man1/heavesim.1 \
         $pydir/heavesim/__init__.py $pydir/heavesim/_layout.py $pydir/heavesim/envs/__init__.py; do
  [ -e "$work/prefix/$f" ] || fail "cmake --install did not install $f"
done
ls "$work"/prefix/$pydir/heavesim/_heavesim*.so > /dev/null || fail "no Python extension installed"

# no installed file holds the build's or the sources' path
if grep -rlF -e "$build" -e "$source" "$work/prefix"; then fail "the files above name $build or $source"; fi
while IFS= read -r -d '' f; do
  if strings -a "$f" | grep -F -e "$build" -e "$source"; then fail "$f embeds a path of the build"; fi
done < <(find "$work/prefix" -type f -name '*.so' -print0; printf '%s\0' "$work/prefix/bin/heavesim")

# the tree moved: everything is found from the files' own places
mv "$work/prefix" "$work/moved"
P=$work/moved
export HEAVESIM_CACHE_DIR=off
unset HEAVESIM_MODULE_DIR HEAVESIM_DATA_DIR HEAVESIM_EXE
cd "$work"
"$P/bin/heavesim" run "$P/share/heavesim/scenarios/default.yaml" --set duration_s=2 --out "$work/run" > "$work/run.log" 2>&1 ||
  { cat "$work/run.log"; fail "the moved tree's heavesim run failed"; }
[ -s "$work/run/summary.json" ] || fail "no summary.json"
# the import module (a mesh hull) and the render module with the installed assets
"$P/bin/heavesim" validate "$P/share/heavesim/scenarios/mesh/raked_barge.yaml" > "$work/mesh.log" 2>&1 ||
  { cat "$work/mesh.log"; fail "a mesh scenario does not validate from the moved tree"; }
"$P/bin/heavesim" render "$work/run" --frames "$work/frames" --size 64x36 --to 0.1 > "$work/render.log" 2>&1 ||
  { cat "$work/render.log"; fail "render from the moved tree failed"; }
ls "$work"/frames/*.png > /dev/null || fail "render wrote no frame"

# the Python package under the moved prefix: the program, the data and a campaign
cat > "$work/campaign.yaml" <<YAML
base: $P/share/heavesim/scenarios/default.yaml
set: {duration_s: 2}
axes:
  sea.amplitude_m: [0.5, 1.0]
criteria: {residual_heave_max_m: 0.3}
YAML
PYTHONPATH=$P/$pydir /usr/bin/python3 - "$P" "$work" <<'PY' || fail "the installed Python package failed"
import os, sys
prefix, work = sys.argv[1], sys.argv[2]
import heavesim
assert heavesim.__file__.startswith(prefix), heavesim.__file__
assert heavesim.cli_path() == os.path.join(prefix, "bin", "heavesim"), heavesim.cli_path()
default = heavesim.data_path("scenarios", "default.yaml")
assert default == os.path.join(prefix, "share", "heavesim", "scenarios", "default.yaml"), default
model = heavesim.Model.from_yaml(default, overrides={"duration_s": 1})
data = heavesim.Data(model)
heavesim.step(model, data, n=10)
result = heavesim.campaign(os.path.join(work, "campaign.yaml"), os.path.join(work, "campaign"), jobs=2)
assert result["exit_code"] == 0, result
try:
    heavesim.data_path("scenarios", "no-such.yaml")
    raise AssertionError("data_path gave a path that does not exist")
except FileNotFoundError:
    pass
print("python: ok")
PY

# a plugin author's build against the installed package
cmake -S "$P/share/heavesim/examples/plugin" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$P" > "$work/plugin.log" 2>&1 &&
  cmake --build "$work/plugin" >> "$work/plugin.log" 2>&1 || { cat "$work/plugin.log"; fail "the example plugin does not build"; }
"$P/bin/heavesim" run "$P/share/heavesim/scenarios/default.yaml" --set duration_s=1 --set control.controller=none \
  --set control.plugin="$work/plugin/ideal_winch.so" --out "$work/plugin-run" > "$work/plugin-run.log" 2>&1 ||
  { cat "$work/plugin-run.log"; fail "a run with the plugin built against the installed package failed"; }
echo "install_test: ok"
