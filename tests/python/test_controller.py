"""A position loop written in Python, against the C++ one it re-implements."""

import math
import random
import struct

import numpy as np
import pytest

import heavesim
from heavesim.controllers import PI, limit
from conftest import CASE1

# Case 1 (regular sea, MPTP's scenario) with the PI's gains written out, 3 s
SETS = {"duration_s": 3, "control.controller": "pi", "control.pi.kp_1ps": 20.0, "control.pi.ki_1ps2": 100.0}


def test_python_pi_equals_the_cpp_pi():
    sets = dict(SETS, duration_s=10)  # the barge's heave builds up to its 2 m swing
    cpp = heavesim.run(heavesim.Model.from_yaml(CASE1, overrides=sets))
    model = heavesim.Model.from_yaml(CASE1, overrides=sets, controller=PI(20.0, 100.0))
    assert model.controller == "python"
    py = heavesim.run(model)
    assert py.keys() == cpp.keys()
    for name in cpp:
        np.testing.assert_allclose(py[name], cpp[name], rtol=0, atol=1e-9, err_msg=name)
    # not vacuous: the drum followed the sea, and other gains give another run
    assert np.ptp(cpp["winch_length_m"]) > 1.0
    other = heavesim.run(heavesim.Model.from_yaml(CASE1, overrides=sets, controller=PI(10.0, 100.0)))
    assert np.max(np.abs(other["load_z_m"] - cpp["load_z_m"])) > 1e-4


def test_the_python_limit_rule_is_the_hosts():
    rng = random.Random(5)
    for _ in range(20000):
        bound, inc = rng.uniform(0.1, 200), rng.uniform(0.01, 100)
        prev = rng.uniform(-bound, bound)
        cand = rng.choice([rng.uniform(-400, 400), prev + inc, prev - inc, bound, -bound, math.inf, math.nan])
        assert limit(cand, prev, bound, inc) == heavesim.limit_command(cand, prev, bound, inc)


class Recorder:
    """Holds the drum's speed at zero and keeps what it was given."""

    def __init__(self):
        self.inputs = []

    def __call__(self, inp):
        self.inputs.append(inp)
        return 0


def test_called_once_per_control_period_with_the_position_loop_input():
    rec = Recorder()
    model = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=rec)
    heavesim.run(model)
    assert len(rec.inputs) == model.total_steps // model.control_every == 300
    times = np.array([i.time_s for i in rec.inputs])
    np.testing.assert_allclose(np.diff(times), model.control_period_s, rtol=1e-9)
    first = rec.inputs[0]
    assert first.period_s == model.control_period_s
    assert first.reference_rad.shape == (31,)  # the longer preview (mpc's Np = 30) + 1
    assert not first.reference_rad.flags.writeable
    assert first.speed_bound_rad_s == pytest.approx(model.speed_bound_mps / model.rope_per_motor_rad)
    assert first.projection == 1.0


def test_an_error_in_the_controller_is_raised_as_itself():
    model = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=lambda inp: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        heavesim.run(model)
    bad = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=lambda inp: "fast")
    with pytest.raises(TypeError, match="float"):
        heavesim.step(bad, heavesim.Data(bad), 1)


def test_commands_are_held_inside_the_limits():
    model = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=lambda inp: 1e9)
    cols = heavesim.run(model, until_s=1.0)
    w = cols["speed_command_mps"]
    assert np.max(np.abs(w)) <= model.speed_bound_mps
    assert np.max(np.abs(w)) == pytest.approx(model.speed_bound_mps)


def test_python_controller_checkpoint():
    model = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=PI())
    straight = heavesim.Data(model)
    heavesim.step(model, straight, 2000)
    half = heavesim.Data(model)
    heavesim.step(model, half, 1000)
    saved = half.save()
    resumed = heavesim.Data(model)
    resumed.restore(saved)
    heavesim.step(model, resumed, 1000)
    # one PI object serves both Data of this model, so its state comes from the checkpoint
    assert np.array_equal(resumed.load_position_m, straight.load_position_m)
    stateless = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=lambda inp: 0.0)
    with pytest.raises(heavesim.PluginError):
        heavesim.Data(stateless).save()


class Marked:
    """A stateless controller whose saved state is a marker, to find its place in a blob."""
    MARK = b"MARKED-STATE-0123456789"

    def __call__(self, inp):
        return 0.0

    def save_state(self):
        return self.MARK

    def load_state(self, state):
        assert state == self.MARK


def test_a_python_controllers_restored_memory_is_checked():
    # the host's memory of the controller (control/command_limit.h CommandMemory) is
    # saved as its 24 bytes before the controller's own: started, W(k-1), W_r(k-1)
    model = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=Marked())
    d = heavesim.Data(model)
    heavesim.step(model, d, 500)
    saved = d.save()
    at = saved.find(Marked.MARK)
    assert at > 0 and saved.find(Marked.MARK, at + 1) == -1
    memory = at - 8 - 24
    assert struct.unpack_from("<Q", saved, at - 8)[0] == len(Marked.MARK)
    assert saved[memory] == 1  # started, a bool's byte
    for what, offset, value, message in [("flag", 0, b"\x02", "started is 2, not a flag"),
                                         ("W(k-1)", 8, struct.pack("<d", math.nan), "the last command"),
                                         ("W(k-1)", 8, struct.pack("<d", 1e6), "beyond its bound"),
                                         ("W_r(k-1)", 16, struct.pack("<d", math.inf), "reference step is infinite")]:
        bad = bytearray(saved)
        bad[memory + offset:memory + offset + len(value)] = value
        with pytest.raises(heavesim.StateError, match=message):
            d.restore(bytes(bad))
        d.restore(saved)
        assert d.save() == saved, what


class Diverging:
    """Holds the drum still for half a second, then returns `value`."""

    def __init__(self, value):
        self.value = value

    def __call__(self, inp):
        return self.value if inp.time_s > 0.5 else 0.0


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_a_non_finite_command_raises_naming_the_controller(value):
    model = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=Diverging(value))
    data = heavesim.Data(model)
    with pytest.raises(ValueError, match=r"Python controller \S*Diverging returned W\(k\) = -?(nan|inf) rad/s "
                                         r"at t = 0\.5 s") as e:
        heavesim.run(model, data)
    assert "finite" in str(e.value)
    # a function is named by its own name
    named = heavesim.Model.from_yaml(CASE1, overrides=SETS, controller=lambda inp: math.nan)
    with pytest.raises(ValueError, match=r"Python controller \S*<lambda> returned"):
        heavesim.step(named, heavesim.Data(named), 20)


FAITHFUL_CASE1 = CASE1.parents[1] / "paper-faithful" / "case1.yaml"


def test_closed_loop_oracle_passes_call_a_python_controller_one_at_a_time():
    # predict.oracle_record: closed_loop runs the closed loop in passes (sim/oracle_record.h),
    # each calling the controller; one PI object shared by them must see one pass at a time
    sets = dict(SETS, duration_s=20, **{"predict.oracle_record": "closed_loop"})
    runs = []
    for _ in range(3):
        model = heavesim.Model.from_yaml(FAITHFUL_CASE1, overrides=sets, controller=PI(20.0, 100.0))
        data = heavesim.Data(model)
        runs.append((heavesim.run(model, data), heavesim.ce_percent(model, data)))
    for cols, ce in runs[1:]:
        assert ce == runs[0][1]
        for name in cols:
            assert np.array_equal(cols[name], runs[0][0][name]), name
    # the C++ PI's closed loop, its passes on threads of their own, is the same run
    cpp_model = heavesim.Model.from_yaml(FAITHFUL_CASE1, overrides=sets)
    cpp_data = heavesim.Data(cpp_model)
    cpp = heavesim.run(cpp_model, cpp_data)
    for name in cpp:
        np.testing.assert_allclose(runs[0][0][name], cpp[name], rtol=0, atol=1e-9, err_msg=name)
    assert heavesim.ce_percent(cpp_model, cpp_data) == pytest.approx(runs[0][1], abs=1e-9)
