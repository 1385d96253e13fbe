"""One fault policy: every Python function that runs the simulation raises
NumericalFault where the command line exits 3. The trigger is the issue's: a rope of
EA = 1e9 N stepped at 100 Hz, where `heavesim run` stops on a blow-up."""

import subprocess

import pytest

import heavesim
from conftest import CASE1

BLOW_UP = {"duration_s": 5, "rope.axial_stiffness_N": 1e9, "physics.rate_Hz": 100}


def test_the_command_line_exits_3_on_this_scenario(tmp_path, heavesim_binary):
    args = [heavesim_binary, "run", str(CASE1), "--out", str(tmp_path / "run")]
    for k, v in BLOW_UP.items():
        args += ["--set", f"{k}={v}"]
    assert subprocess.run(args, capture_output=True).returncode == 3


@pytest.mark.parametrize("controller", ["none", "pi"])
def test_step_raises(controller):
    model = heavesim.Model.from_yaml(CASE1, overrides=dict(BLOW_UP, **{"control.controller": controller}))
    data = heavesim.Data(model)
    with pytest.raises(heavesim.NumericalFault) as e:
        heavesim.step(model, data, model.total_steps)
    assert e.value.reason and str(e.value) == e.value.reason
    assert data.step < model.total_steps


@pytest.mark.parametrize("controller", ["none", "pi"])
def test_run_raises_with_the_columns_up_to_the_fault(controller):
    model = heavesim.Model.from_yaml(CASE1, overrides=dict(BLOW_UP, **{"control.controller": controller}))
    with pytest.raises(heavesim.NumericalFault) as e:
        heavesim.run(model)
    assert e.value.reason
    t = e.value.result["time_s"]
    assert 0 < len(t) and t[-1] < model.duration_s


def test_compare_raises_with_the_table(tmp_path):
    with pytest.raises(heavesim.NumericalFault) as e:
        heavesim.compare([CASE1], tmp_path / "cmp", controllers=["pi"], overrides=BLOW_UP)
    table = e.value.result
    assert len(table) == 1 and table[0]["status"] != "ok"
    assert "case1 / pi:" in e.value.reason
    assert (tmp_path / "cmp" / "table.json").exists()


def test_compare_without_a_fault_returns_the_table(tmp_path):
    table = heavesim.compare([CASE1], tmp_path / "cmp", controllers=["pi"], overrides={"duration_s": 1})
    assert [row["status"] for row in table] == ["ok"]


def test_campaign_raises_with_its_result(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(f"""base: {CASE1}
set: {{duration_s: 5, rope.axial_stiffness_N: 1e9, physics.rate_Hz: 100, control.controller: pi}}
axes:
  sea.period_s: [7, 9]
criteria: {{residual_heave_max_m: 0.3}}
""")
    with pytest.raises(heavesim.NumericalFault) as e:
        heavesim.campaign(path, tmp_path / "out")
    assert e.value.result["exit_code"] == 3
    assert e.value.result["summary"]
    assert "did not run to their end" in e.value.reason


def test_ce_percent_of_a_faulted_run_raises():
    model = heavesim.Model.from_yaml(CASE1, overrides=dict(BLOW_UP, **{"control.controller": "pi"}))
    # the passive pre-run CE divides by stopped on the same blow-up
    with pytest.raises(heavesim.NumericalFault, match="passive pre-run"):
        heavesim.ce_percent(model, heavesim.Data(model))
    data = heavesim.Data(model)
    with pytest.raises(heavesim.NumericalFault):
        heavesim.step(model, data, model.total_steps)
    with pytest.raises(heavesim.NumericalFault, match="this Data's run stopped on a fault"):
        heavesim.ce_percent(model, data)
    # a run without a fault has its CE
    fine = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 2, "control.controller": "pi"})
    ok = heavesim.Data(fine)
    heavesim.step(fine, ok, fine.total_steps)
    assert 0 < heavesim.ce_percent(fine, ok) < 100
