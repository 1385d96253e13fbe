"""Data: numpy views of the state, step() through Run, checkpoints."""

import threading
import time

import numpy as np
import pytest

import heavesim
from conftest import CASE1


@pytest.fixture(scope="module")
def passive():
    return heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 3, "control.controller": "none"})


@pytest.fixture(scope="module")
def driven():
    return heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 3, "control.controller": "pi"})


def test_views_are_read_only_and_follow_the_data(passive):
    d = heavesim.Data(passive)
    tip = d.boom_tip_m
    load = d.load_position_m
    assert tip.shape == (3,) and tip.dtype == np.float64
    with pytest.raises(ValueError):
        tip[0] = 1.0
    before = tip.copy()
    heavesim.step(passive, d, 500)
    # the same array now shows the state 0.5 s later: the barge moved the boom tip
    assert not np.array_equal(before, tip)
    assert np.array_equal(tip, d.boom_tip_m)
    assert d.step_count == 500 and d.time_s == pytest.approx(0.5, abs=1e-12)
    # the rope is the distance from the boom tip to the load centre (independent check)
    assert d.rope_length_m == pytest.approx(np.linalg.norm(load - tip), rel=1e-9)
    q = d.hull_quaternion_wxyz
    assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-12)
    assert d.rope_tension_N > 0.5 * 1000 * 9.81  # the 1 t payload hangs on it


def test_a_view_keeps_its_data_alive(passive):
    d = heavesim.Data(passive)
    heavesim.step(passive, d, 10)
    v = d.load_position_m
    expected = v.copy()
    del d
    assert np.array_equal(v, expected)


def same_state(a, b):
    """Every column of the present row and the velocities equal to the bit (the saved
    bytes themselves hold wall-clock timings and struct padding, so they may differ)."""
    assert a.step_count == b.step_count
    assert a.sample() == b.sample()
    for name in ("hull_velocity_mps", "hull_angular_velocity_rad_s", "load_velocity_mps", "boom_tip_velocity_mps"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    return True


def test_step_n_equals_n_single_steps(passive):
    a, b = heavesim.Data(passive), heavesim.Data(passive)
    heavesim.step(passive, a, 250)
    for _ in range(250):
        heavesim.step(passive, b)
    assert same_state(a, b)


def test_drive_state_only_where_driven(passive, driven):
    assert heavesim.Data(passive).motor_speed_rad_s is None
    assert heavesim.Data(passive).telemetry == {}
    d = heavesim.Data(driven)
    heavesim.step(driven, d, 300)
    assert isinstance(d.motor_speed_rad_s, float) and isinstance(d.i_q_A, float)
    assert d.telemetry["i_q_A"] == d.i_q_A
    # the drum holds the 1 t load: torque-producing current flows
    assert abs(d.i_q_A) > 1.0


def test_checkpoint_resumes_exactly(driven):
    straight = heavesim.Data(driven)
    heavesim.step(driven, straight, 1000)
    half = heavesim.Data(driven)
    heavesim.step(driven, half, 500)
    state = half.save()
    resumed = heavesim.Data(driven)
    resumed.restore(state)
    assert resumed.step_count == 500
    heavesim.step(driven, resumed, 500)
    assert same_state(resumed, straight)
    c = half.copy()
    heavesim.step(driven, c, 500)
    assert same_state(c, straight)
    assert half.step_count == 500  # the copy is independent


def test_wrong_model_and_bad_state_are_refused(passive, driven):
    d = heavesim.Data(driven)
    with pytest.raises(ValueError, match="another Model"):
        heavesim.step(passive, d)
    with pytest.raises(heavesim.StateError):
        heavesim.Data(passive).restore(d.save())
    with pytest.raises(heavesim.StateError):
        d.restore(d.save()[:-5])
    with pytest.raises(ValueError):
        heavesim.step(driven, d, -1)


def test_step_releases_the_gil(passive):
    d = heavesim.Data(passive)
    started = threading.Event()
    times = {}
    n = 20000  # ~0.1 s of steps: long against a busy machine's scheduling delays

    def work():
        started.set()
        heavesim.step(passive, d, n)
        times["end"] = time.perf_counter()

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    # the main thread runs again while the step is under way only if the step let go of
    # the GIL; holding it, the step would have to end (and "end" be set) first
    during_step = "end" not in times
    t.join()
    assert d.step_count == n
    assert during_step


class Flaky:
    """Holds the drum still; raises once, at its 50th call."""

    def __init__(self):
        self.calls = 0

    def __call__(self, inp):
        self.calls += 1
        if self.calls == 50:
            raise KeyError("flaky")
        return 0.0

    def save_state(self):
        return b""

    def load_state(self, state):
        pass


def test_a_data_left_part_stepped_or_part_restored_is_not_stepped_on(driven):
    # an exception out of the middle of a step (here the controller's) leaves the blocks
    # before it stepped and those after it not: the Data refuses to go on from there
    model = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 3, "control.controller": "pi"},
                                     controller=Flaky())
    d = heavesim.Data(model)
    heavesim.step(model, d, 300)
    saved = d.save()
    with pytest.raises(KeyError):
        heavesim.step(model, d, 1000)
    for use in (lambda: heavesim.step(model, d, 1), lambda: heavesim.run(model, d), lambda: d.copy(),
                lambda: d.save()):
        with pytest.raises(RuntimeError, match="part-stepped"):
            use()
    # back to a saved state, it goes on as a Data never broken
    d.restore(saved)
    heavesim.step(model, d, 1000)
    straight = heavesim.Data(model)
    heavesim.step(model, straight, 1300)
    assert same_state(d, straight)
    # a restore that fails part way: the same, until good bytes come back
    good = heavesim.Data(driven)
    heavesim.step(driven, good, 100)
    blob = good.save()
    other = heavesim.Data(driven)
    with pytest.raises(heavesim.StateError):
        other.restore(blob[:-5])
    with pytest.raises(RuntimeError, match="partly restored"):
        heavesim.step(driven, other, 1)
    other.restore(blob)
    heavesim.step(driven, other, 100)
    heavesim.step(driven, good, 100)
    assert same_state(other, good)
