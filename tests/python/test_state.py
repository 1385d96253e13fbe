"""Named accessors (data.body, data.site, data.rope, data.drive), state set through
the engine (sim/set_state.h), reset() and step_many()."""

import math

import numpy as np
import pytest

import heavesim
import heavesim.controllers
from conftest import CASE1

PASSIVE = {"duration_s": 2, "control.controller": "none"}
BLOW_UP = {"duration_s": 5, "rope.axial_stiffness_N": 1e9, "physics.rate_Hz": 100}


@pytest.fixture(scope="module")
def passive():
    return heavesim.Model.from_yaml(CASE1, overrides=PASSIVE)


@pytest.fixture(scope="module")
def driven():
    return heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 2})


def physics(d):
    """The bodies' state as one vector (what a constructed run must match)."""
    return np.concatenate([d.body("hull").position_m, d.body("hull").quaternion_wxyz, d.body("hull").velocity_mps,
                           d.body("load").position_m, d.body("load").velocity_mps, d.site("boom_tip").position_m,
                           [d.rope.length_m, d.rope.paid_out_m, d.rope.tension_N]])


def test_named_accessors_read_what_the_flat_names_read(passive):
    d = heavesim.Data(passive)
    heavesim.step(passive, d, 300)
    hull, load, tip = d.body("hull"), d.body("load"), d.site("boom_tip")
    assert hull.name == "hull" and load.name == "load" and tip.name == "boom_tip"
    assert np.array_equal(hull.position_m, d.hull_position_m)
    assert np.array_equal(hull.quaternion_wxyz, d.hull_quaternion_wxyz)
    assert np.array_equal(hull.roll_pitch_yaw_rad, d.hull_roll_pitch_yaw_rad)
    assert np.array_equal(hull.velocity_mps, d.hull_velocity_mps)
    assert np.array_equal(hull.angular_velocity_rad_s, d.hull_angular_velocity_rad_s)
    assert np.array_equal(load.position_m, d.load_position_m)
    assert np.array_equal(load.velocity_mps, d.load_velocity_mps)
    assert np.array_equal(tip.position_m, d.boom_tip_m) and np.array_equal(tip.velocity_mps, d.boom_tip_velocity_mps)
    assert (d.rope.length_m, d.rope.rate_mps, d.rope.tension_N) == (d.rope_length_m, d.rope_rate_mps, d.rope_tension_N)
    assert (d.rope.paid_out_m, d.rope.paid_out_rate_mps) == (d.winch_length_m, d.winch_rate_mps)
    assert (d.rope.alpha_rad, d.rope.beta_rad) == (d.alpha_rad, d.beta_rad)
    assert d.rope.slack == (d.rope.tension_N <= 0.0)
    assert passive.body_names == ["hull", "load"] and passive.site_names == ["boom_tip"]


def test_views_follow_the_data_and_are_read_only(passive):
    d = heavesim.Data(passive)
    hull = d.body("hull")
    z = hull.position_m
    before = float(z[2])
    heavesim.step(passive, d, 200)
    assert z[2] != before  # a view, as MjData's arrays
    with pytest.raises(ValueError):
        z[0] = 1.0
    with pytest.raises(KeyError, match="bodies: hull, load"):
        d.body("barge")
    with pytest.raises(KeyError, match="sites: boom_tip"):
        d.site("tip")


def test_drive_view(passive, driven):
    assert heavesim.Data(passive).drive.telemetry == {}
    assert heavesim.Data(passive).drive.motor_speed_rad_s is None
    d = heavesim.Data(driven)
    heavesim.step(driven, d, 50)
    assert d.drive.motor_speed_rad_s == d.motor_speed_rad_s and d.drive.i_q_A == d.i_q_A
    assert d.drive.telemetry == d.telemetry and "i_d_A" in d.drive.telemetry


def test_set_step_0_read_back(passive):
    d = heavesim.Data(passive)
    heavesim.step(passive, d, 100)
    hull = d.body("hull")
    rope_before = d.body("load").position_m - d.site("boom_tip").position_m
    hull.position_m = [1.0, -2.0, 3.5]
    roll = 0.05
    q = [math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0]
    hull.quaternion_wxyz = q
    hull.velocity_mps = (0.25, 0.0, -0.5)
    hull.angular_velocity_rad_s = np.array([0.01, 0.02, 0.0])
    heavesim.step(passive, d, 0)
    assert np.array_equal(hull.position_m, [1.0, -2.0, 3.5])
    assert np.allclose(hull.quaternion_wxyz, q, atol=1e-15)
    assert hull.roll_pitch_yaw_rad[0] == pytest.approx(roll, abs=1e-12)
    assert np.array_equal(hull.velocity_mps, [0.25, 0.0, -0.5])
    assert np.array_equal(hull.angular_velocity_rad_s, [0.01, 0.02, 0.0])
    # the crane goes with the hull; the rope keeps its direction and length in the world
    offset = d.site("boom_tip").position_m - hull.position_m
    assert np.linalg.norm(offset) == pytest.approx(np.linalg.norm(passive_tip_offset(passive)), rel=1e-12)
    rope_after = d.body("load").position_m - d.site("boom_tip").position_m
    assert np.allclose(rope_after, rope_before, atol=1e-12)
    assert d.rope.length_m == pytest.approx(np.linalg.norm(rope_before), rel=1e-12)
    # the boom tip's velocity is the hull's twist at the tip
    assert np.allclose(d.site("boom_tip").velocity_mps,
                       hull.velocity_mps + np.cross(hull.angular_velocity_rad_s, offset), atol=1e-12)
    d.rope.paid_out_m = 30.0
    heavesim.step(passive, d, 0)
    assert d.rope.paid_out_m == 30.0 and d.rope.length_m == pytest.approx(30.0, abs=1e-12)


def passive_tip_offset(model):
    d = heavesim.Data(model)
    return d.site("boom_tip").position_m - d.body("hull").position_m


def test_the_next_step_starts_from_the_state_set(passive):
    d = heavesim.Data(passive)
    heavesim.step(passive, d, 100)
    x0 = d.body("hull").position_m.copy()
    d.body("hull").velocity_mps = x_velocity = np.array([2.0, 0.0, 0.0])
    dt = passive.physics_dt_s
    heavesim.step(passive, d, 1)
    # one step of 1 ms at 2 m/s: 2 mm east (the forces change the speed by far less)
    assert d.body("hull").position_m[0] - x0[0] == pytest.approx(x_velocity[0] * dt, rel=1e-2)


def test_paying_out_at_t0_is_the_run_made_with_that_rope(passive):
    # a run made with rope.length_m = 30 and one made with 25 and paid out to 30 before its
    # first step: the same bodies, step for step
    longer = heavesim.Model.from_yaml(CASE1, overrides=dict(PASSIVE, **{"rope.length_m": 30.0}))
    made = heavesim.Data(longer)
    paid = heavesim.Data(passive)
    paid.rope.paid_out_m = 30.0
    assert np.array_equal(physics(made), physics(paid))
    for _ in range(4):
        heavesim.step(longer, made, 250)
        heavesim.step(passive, paid, 250)
        assert np.array_equal(physics(made), physics(paid)), (physics(made) - physics(paid))


def test_a_state_set_is_whole(passive):
    # what was set is all there is: saved and restored into a new Data, it steps the same
    d = heavesim.Data(passive)
    heavesim.step(passive, d, 150)
    d.body("hull").position_m = d.body("hull").position_m + [0.0, 0.0, 0.3]
    d.body("hull").angular_velocity_rad_s = [0.0, 0.01, 0.0]
    d.rope.paid_out_m = 27.0
    other = heavesim.Data(passive)
    other.restore(d.save())
    heavesim.step(passive, d, 400)
    heavesim.step(passive, other, 400)
    assert d.save() == other.save()
    # and it moved: a hull lifted 0.3 m falls back, the rope stays at 27 m (no pay-out speed)
    assert d.rope.paid_out_m == pytest.approx(27.0, abs=1e-9)


def test_setting_the_pose_it_has_changes_nothing_of_the_bodies(passive):
    a, b = heavesim.Data(passive), heavesim.Data(passive)
    heavesim.step(passive, a, 100)
    heavesim.step(passive, b, 100)
    b.body("hull").position_m = b.body("hull").position_m.copy()
    b.body("hull").quaternion_wxyz = b.body("hull").quaternion_wxyz
    b.body("hull").velocity_mps = b.body("hull").velocity_mps.copy()
    assert np.array_equal(physics(a), physics(b))
    heavesim.step(passive, a, 500)
    heavesim.step(passive, b, 500)
    assert a.save() == b.save()


def test_bad_values_are_refused_and_change_nothing(passive, driven):
    d = heavesim.Data(passive)
    heavesim.step(passive, d, 10)
    before = d.save()
    hull = d.body("hull")
    with pytest.raises(ValueError, match="takes 3 numbers"):
        hull.position_m = [1.0, 2.0]
    with pytest.raises(ValueError, match="finite"):
        hull.position_m = [math.nan, 0.0, 0.0]
    with pytest.raises(ValueError, match="unit quaternion"):
        hull.quaternion_wxyz = [2.0, 0.0, 0.0, 0.0]
    with pytest.raises(ValueError, match="finite"):
        hull.velocity_mps = [math.inf, 0.0, 0.0]
    with pytest.raises(ValueError, match="follows the rope"):
        d.body("load").position_m = [0.0, 0.0, 0.0]
    with pytest.raises(AttributeError, match="paid_out_m"):
        d.rope.length_m = 20.0
    with pytest.raises(ValueError, match="min_length_m"):
        d.rope.paid_out_m = 1000.0
    with pytest.raises(ValueError, match="min_length_m"):
        d.rope.paid_out_m = math.nan
    assert d.save() == before
    dd = heavesim.Data(driven)
    with pytest.raises(ValueError, match="driven"):
        dd.rope.paid_out_m = 20.0


def test_reset_is_a_new_data(driven):
    d = heavesim.Data(driven)
    fresh = heavesim.Data(driven).save()
    heavesim.step(driven, d, 700)
    d.body("hull").position_m = [5.0, 5.0, 5.0]
    heavesim.reset(driven, d)
    assert d.step_count == 0 and d.time_s == 0.0
    assert d.save() == fresh
    other = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 2})
    with pytest.raises(ValueError, match="another Model"):
        heavesim.reset(other, d)


def test_reset_mends_a_broken_data():
    calls = {"n": 0, "resets": 0}

    class Failing:
        def reset(self):
            calls["resets"] += 1

        def __call__(self, inp):
            calls["n"] += 1
            if calls["n"] == 3:
                raise ArithmeticError("third call")
            return 0.0

    model = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 1, "control.controller": "pi"},
                                     controller=Failing())
    d = heavesim.Data(model)
    with pytest.raises(ArithmeticError):
        heavesim.step(model, d, 100)
    with pytest.raises(RuntimeError, match="part-stepped"):
        heavesim.step(model, d, 1)
    resets = calls["resets"]
    heavesim.reset(model, d)
    assert calls["resets"] == resets + 1
    heavesim.step(model, d, 50)
    assert d.step_count == 50


def test_step_many_steps_each_as_step_would(passive):
    alone = [heavesim.Data(passive) for _ in range(3)]
    together = [heavesim.Data(passive) for _ in range(3)]
    for i, (a, b) in enumerate(zip(alone, together)):
        heavesim.step(passive, a, 37 * i)  # three different states
        heavesim.step(passive, b, 37 * i)
    for threads in (1, 2, 3):
        for a in alone:
            heavesim.step(passive, a, 120)
        assert heavesim.step_many(passive, together, 120, threads=threads) == [None, None, None]
        assert [a.save() for a in alone] == [b.save() for b in together]


def test_step_many_of_more_data_than_the_nesting_bound_is_one_level():
    # one call is one level of nested steps (at most 8), however many Data it steps: a
    # vector env of 32 steps as 32 envs stepped one by one would
    passive_model = heavesim.Model.from_yaml(CASE1, overrides=PASSIVE)
    alone = [heavesim.Data(passive_model) for _ in range(32)]
    together = [heavesim.Data(passive_model) for _ in range(32)]
    for a in alone:
        heavesim.step(passive_model, a, 20)
    assert heavesim.step_many(passive_model, together, 20, threads=2) == [None] * 32
    assert [a.save() for a in alone] == [b.save() for b in together]


def test_step_many_with_a_model_per_data_and_a_fault():
    ok = heavesim.Model.from_yaml(CASE1, overrides=PASSIVE)
    bad = heavesim.Model.from_yaml(CASE1, overrides=dict(BLOW_UP, **{"control.controller": "none"}))
    datas = [heavesim.Data(ok), heavesim.Data(bad)]
    out = heavesim.step_many([ok, bad], datas, 500)
    assert out[0] is None and isinstance(out[1], str) and out[1]
    assert datas[0].step_count == 500 and datas[1].step_count < 500
    # the same stop as step() alone gives
    alone = heavesim.Data(bad)
    with pytest.raises(heavesim.NumericalFault) as e:
        heavesim.step(bad, alone, 500)
    assert e.value.reason == out[1] and alone.step_count == datas[1].step_count


def test_step_many_refuses_before_stepping_anything(passive):
    d = heavesim.Data(passive)
    with pytest.raises(ValueError, match="twice"):
        heavesim.step_many(passive, [d, d], 10)
    with pytest.raises(ValueError, match="2 models for 1 Data"):
        heavesim.step_many([passive, passive], [d], 10)
    with pytest.raises(ValueError, match="n must be >= 0"):
        heavesim.step_many(passive, [d], -1)
    shared = heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 1}, controller=lambda inp: 0.0)
    with pytest.raises(ValueError, match="a Model per Data"):
        heavesim.step_many(shared, [heavesim.Data(shared), heavesim.Data(shared)], 10)
    assert d.step_count == 0


def test_step_many_with_python_controllers_matches_step():
    def make():
        return heavesim.Model.from_yaml(CASE1, overrides={"duration_s": 1, "control.controller": "pi"},
                                        controller=heavesim.controllers.PI())
    models = [make() for _ in range(2)]
    alone = [heavesim.Data(m) for m in models]
    for m, d in zip(models, alone):
        heavesim.step(m, d, 300)
    models2 = [make() for _ in range(2)]
    together = [heavesim.Data(m) for m in models2]
    assert heavesim.step_many(models2, together, 300) == [None, None]
    for a, b in zip(alone, together):
        assert np.array_equal(physics(a), physics(b))


def test_held_command_is_the_python_loop_returning_the_same():
    # a HeldCommand holding W and a Python callable returning W: the same run, and the
    # same input recorded as the callable is given
    seen = {}

    def constant(inp):
        seen["inp"] = inp
        return 3.0

    held = heavesim.HeldCommand()
    assert not held.seen
    with pytest.raises(ValueError, match="not run yet"):
        held.motor_angle_rad
    with pytest.raises(ValueError, match="finite"):
        held.command_rad_s = math.nan
    held.command_rad_s = 3.0
    over = {"duration_s": 1, "control.controller": "pi"}
    a = heavesim.Model.from_yaml(CASE1, overrides=over, controller=held)
    b = heavesim.Model.from_yaml(CASE1, overrides=over, controller=constant)
    da, db = heavesim.Data(a), heavesim.Data(b)
    heavesim.step(a, da, 250)
    heavesim.step(b, db, 250)
    assert np.array_equal(physics(da), physics(db)) and da.sample() == db.sample()
    inp = seen["inp"]
    assert held.seen and held.time_s == inp.time_s and held.motor_angle_rad == inp.motor_angle_rad
    assert held.reference_rad == list(inp.reference_rad)
    assert held.previous_command_rad_s == inp.previous_command_rad_s
    assert held.speed_bound_rad_s == inp.speed_bound_rad_s
    with pytest.raises(heavesim.PluginError):  # its agent's state is not in it
        da.save()
