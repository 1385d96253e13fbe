"""run(): the command line's loop and columns, into numpy; compare()."""

import json
import subprocess

import numpy as np
import pandas as pd
import pytest

import heavesim
from conftest import CASE1


def cli_run(binary, tmp_path, sets):
    out = tmp_path / "cli"
    args = [binary, "run", str(CASE1), "--out", str(out), "--force"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, check=True, capture_output=True)
    return pd.read_csv(out / "timeseries.csv"), json.loads((out / "summary.json").read_text())


def test_run_gives_the_cli_timeseries(tmp_path, heavesim_binary):
    sets = {"duration_s": 2, "control.controller": "pi"}
    csv, summary = cli_run(heavesim_binary, tmp_path, [f"{k}={v}" for k, v in sets.items()])
    model = heavesim.Model.from_yaml(CASE1, overrides=sets)
    data = heavesim.Data(model)
    cols = heavesim.run(model, data)
    assert list(cols) == list(csv.columns)
    assert list(cols)[:len(heavesim.timeseries_columns())] == heavesim.timeseries_columns()
    assert len(csv) == 101  # 2 s at 50 Hz, t = 0 included
    for name in csv.columns:
        # the CSV holds 10 significant digits
        np.testing.assert_allclose(cols[name], csv[name].to_numpy(), rtol=1e-9, atol=1e-12, err_msg=name)
    # the statistics of the same loop: summary.json's CE to its printed precision
    assert heavesim.ce_percent(model, data) == pytest.approx(summary["compensation"]["ce_percent"], rel=1e-12)


def test_dataframe_and_continuing_a_run():
    model = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 2, "control.controller": "none"})
    whole = pd.DataFrame(heavesim.run(model))
    data = heavesim.Data(model)
    first = pd.DataFrame(heavesim.run(model, data, until_s=0.8))
    rest = pd.DataFrame(heavesim.run(model, data))
    assert len(first) == 41 and len(rest) == 60  # the row at 0.8 s is not repeated
    joined = pd.concat([first, rest], ignore_index=True)
    assert joined.equals(whole)
    assert heavesim.ce_percent(model, data) is None  # no compensation in a passive run


def test_compare_writes_the_table(tmp_path):
    out = tmp_path / "cmp"
    table = heavesim.compare([CASE1], out, controllers=["pi"], overrides={"duration_s": 1})
    assert (out / "table.md").exists()
    text = json.dumps(table)
    assert "case1" in text and "pi" in text
    with pytest.raises(heavesim.ScenarioError):
        heavesim.compare([CASE1], tmp_path / "bad", controllers=["pi"], overrides={"rope.length_m": -1})
    with pytest.raises(ValueError, match="unknown controller"):
        heavesim.compare([CASE1], tmp_path / "bad", controllers=["lqr"])


def test_a_fault_stops_the_run_as_the_cli_does(tmp_path, heavesim_binary):
    # a tension limit of 1.02 x the load's weight: the first wave crest trips it (it peaks at
    # 1.03 in the first 10 s)
    sets = {"duration_s": 10, "control.controller": "none", "physics.max_tension_factor": 1.02}
    out = tmp_path / "cli"
    args = [heavesim_binary, "run", str(CASE1), "--out", str(out), "--force"]
    for k, v in sets.items():
        args += ["--set", f"{k}={v}"]
    assert subprocess.run(args, capture_output=True).returncode == 3
    summary = json.loads((out / "summary.json").read_text())
    csv = pd.read_csv(out / "timeseries.csv")
    model = heavesim.Model.from_yaml(CASE1, overrides=sets)
    with pytest.raises(heavesim.NumericalFault) as info:
        heavesim.run(model)
    e = info.value
    assert isinstance(e, RuntimeError)
    assert e.reason == summary["reason"] and "rope tension" in e.reason
    # the columns up to the fault, the faulted state last, as in the CSV
    assert len(e.result["time_s"]) == len(csv)
    np.testing.assert_allclose(e.result["rope_tension_N"], csv["rope_tension_N"], rtol=1e-9)
    data = heavesim.Data(model)
    with pytest.raises(heavesim.NumericalFault):
        heavesim.step(model, data, model.total_steps)
    assert data.step_count == summary["steps"]
