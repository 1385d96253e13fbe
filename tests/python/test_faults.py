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
    assert data.step_count < model.total_steps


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


# Case 1's passive lift on the 16 mm wire with a breaking load below its first wave's
# tension: the rope parts (the command line exits 4), a physical outcome, not a fault
PARTS = {"duration_s": 20, "rope.axial_stiffness_N": 1.2e7, "control.controller": "none", "rope.mbl_N": 1.0e4}


def test_a_parted_rope_is_rope_parted_not_a_numerical_fault(tmp_path, heavesim_binary):
    args = [heavesim_binary, "run", str(CASE1), "--out", str(tmp_path / "run")]
    for k, v in PARTS.items():
        args += ["--set", f"{k}={v}"]
    assert subprocess.run(args, capture_output=True).returncode == 4
    model = heavesim.Model.from_yaml(CASE1, overrides=PARTS)
    with pytest.raises(heavesim.RopeParted) as e:
        heavesim.run(model)
    assert not isinstance(e.value, heavesim.NumericalFault)
    assert e.value.tension_N > 1.0e4
    assert 0.0 < e.value.time_s < 20.0
    assert e.value.result["time_s"][-1] <= e.value.time_s + 1e-9
    data = heavesim.Data(model)
    with pytest.raises(heavesim.RopeParted):
        heavesim.step(model, data, model.total_steps)
    assert data.step_count < model.total_steps


def test_compare_returns_a_parted_rope_as_a_cell_of_its_table(tmp_path):
    table = heavesim.compare([CASE1], tmp_path / "cmp", controllers=["pi"], overrides=dict(PARTS, **{"control.controller": "pi"}))
    assert [row["status"] for row in table] == ["rope_parted"]
    assert "ce_percent" not in table[0]
