"""heavesim/_paths.py: the package finds its program, modules and data from its own folder
(here the build tree's build/python/heavesim), and says so when a file is not there."""

import os
import subprocess
import sys

import pytest

import heavesim
from conftest import ROOT


def test_data_path_is_the_build_trees_share_heavesim():
    path = heavesim.data_path("scenarios", "default.yaml")
    build = os.path.dirname(os.path.dirname(os.path.dirname(heavesim.__file__)))
    assert path == os.path.join(build, "share", "heavesim", "scenarios", "default.yaml")
    # the build tree's data directory links the sources' scenarios
    with open(path, encoding="utf-8") as shipped, open(ROOT / "scenarios" / "default.yaml", encoding="utf-8") as source:
        assert shipped.read() == source.read()


def test_a_missing_data_file_raises_with_the_directory():
    with pytest.raises(FileNotFoundError, match="no-such.yaml"):
        heavesim.data_path("scenarios", "no-such.yaml")


def test_cli_path_is_the_build_trees_program(monkeypatch):
    monkeypatch.delenv("HEAVESIM_EXE", raising=False)
    assert heavesim.cli_path() == os.environ.get("HEAVESIM_BINARY", str(ROOT / "build" / "heavesim"))
    monkeypatch.setenv("HEAVESIM_EXE", "/nonexistent/heavesim")
    with pytest.raises(FileNotFoundError, match="HEAVESIM_EXE"):
        heavesim.cli_path()


def test_the_console_script_runs_the_packages_program():
    out = subprocess.run([sys.executable, "-m", "heavesim._cli", "--version"], capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": os.path.dirname(os.path.dirname(heavesim.__file__))})
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip()


def test_a_mesh_scenario_opens_the_import_module_from_the_package():
    # the interpreter is no HeaveSim program: the module folder comes from the package
    model = heavesim.Model.from_yaml(heavesim.data_path("scenarios", "mesh", "raked_barge.yaml"),
                                     overrides={"duration_s": 0.1})
    heavesim.run(model)
