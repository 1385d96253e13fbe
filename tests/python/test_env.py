"""HeaveCompensationEnv: Gymnasium's Env API on seeded irregular seas."""

import os
import subprocess
import sys

import numpy as np
import pytest

from heavesim.envs import Box, HeaveCompensationEnv


@pytest.fixture(scope="module")
def env():
    return HeaveCompensationEnv(episode_s=3.0)


def episode(env, seed, actions):
    obs, info = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for a in actions:
        obs, r, terminated, truncated, info = env.step(np.array([a]))
        out.append(obs)
        rewards.append(r)
        if terminated or truncated:
            break
    return np.array(out), np.array(rewards), info


def test_same_seed_same_episode(env):
    actions = np.sin(np.arange(60) * 0.1) * 0.5
    a = episode(env, 3, actions)
    b = episode(HeaveCompensationEnv(episode_s=3.0), 3, actions)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert a[2]["sea_seed"] == b[2]["sea_seed"]
    c = episode(env, 4, actions)
    assert c[2]["sea_seed"] != a[2]["sea_seed"]
    assert not np.array_equal(a[0], c[0])  # another sea


def test_options_name_the_sea(env):
    obs, info = env.reset(options={"sea_seed": 77})
    assert info["sea_seed"] == 77
    again, _ = env.reset(seed=123, options={"sea_seed": 77})
    assert np.array_equal(obs, again)
    with pytest.raises(ValueError, match="unknown options"):
        env.reset(options={"hs_m": 3})


def test_random_policy_200_steps_inside_the_spaces(env):
    env.action_space.seed(0)
    obs, info = env.reset(seed=11)
    assert env.observation_space.contains(obs)
    steps = 0
    for _ in range(200):
        action = env.action_space.sample()
        assert env.action_space.contains(action)
        obs, reward, terminated, truncated, info = env.step(action)
        steps += 1
        assert env.observation_space.contains(obs), obs
        assert isinstance(reward, float) and reward <= 0.0
        assert {"time_s", "load_error_m", "sea_seed"} <= info.keys()
        if terminated or truncated:
            obs, info = env.reset()
    assert steps == 200
    assert env.data.time_s > 0


def test_reward_is_minus_the_squared_error_plus_penalties(env):
    env.reset(seed=2)
    bound = env.action_space.high[0]
    _, r, terminated, _, info = env.step(np.array([0.5 * bound]))
    assert not terminated
    assert r == pytest.approx(-info["load_error_m"] ** 2, rel=1e-12)
    _, r, terminated, _, info = env.step(np.array([2.0 * bound]))  # one bound beyond the box
    assert not terminated
    assert r == pytest.approx(-info["load_error_m"] ** 2 - env.action_penalty * 1.0, rel=1e-12)


def test_the_action_drives_the_drum(env):
    env.reset(seed=5)
    bound = env.action_space.high[0]
    for _ in range(30):
        obs, *_ = env.step(np.array([bound]))
    # the drum pays out at the commanded speed after the speed loop's lag
    assert obs[2] == pytest.approx(bound, rel=0.05)
    assert obs[3] == pytest.approx(bound, rel=1e-12)


def test_truncated_at_the_episode_end():
    env = HeaveCompensationEnv(episode_s=0.2)
    env.reset(seed=1)
    flags = [env.step(np.zeros(1))[3] for _ in range(19)]
    assert flags == [False] * 18 + [True]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(1))


def test_box():
    b = Box(-1.0, 2.0, shape=(3,), seed=4)
    x = b.sample()
    assert b.contains(x) and x.shape == (3,) and x.dtype == np.float64
    assert np.array_equal(Box(-1.0, 2.0, shape=(3,), seed=4).sample(), x)
    assert not b.contains(np.array([0.0, 0.0, 2.5]))
    assert not b.contains(np.zeros(2))
    assert b.contains(np.zeros(3, dtype=np.float32))  # casts safely
    assert not Box(0, 1, shape=(1,), dtype=np.float32).contains(np.zeros(1))  # float64 does not
    with pytest.raises(ValueError):
        Box(1.0, 0.0, shape=(1,))


def test_bad_arguments():
    with pytest.raises(ValueError):
        HeaveCompensationEnv(action_mode="torque")
    e = HeaveCompensationEnv(episode_s=0.5)
    e.reset(seed=0)
    with pytest.raises(ValueError):
        e.step(np.array([np.nan]))


def test_the_rest_of_the_env_api(env):
    env.reset(seed=9)
    assert env.unwrapped is env and env.render_mode is None and env.render() is None
    first = env.np_random.integers(1, 2**31 - 1)
    env.reset(seed=9)
    assert env.np_random.integers(1, 2**31 - 1) == first  # reseeded, then one sea drawn, as before


def test_seeding_follows_gymnasium():
    # gymnasium.Env's contract (heavesim/envs/core.py without gymnasium): reset(seed=s)
    # makes np_random from s and np_random_seed is s; reading them reseeds nothing
    a = HeaveCompensationEnv(episode_s=0.1)
    b = HeaveCompensationEnv(episode_s=0.1)
    a.reset(seed=42)
    b.reset(seed=42)
    assert a.np_random_seed == 42
    assert a.np_random_seed == 42  # a second read is the same, and changed nothing
    _, next_a = a.reset()
    _, next_b = b.reset()
    assert next_a["sea_seed"] == next_b["sea_seed"]
    # np_random is numpy's PCG64 on SeedSequence(42): default_rng(42)'s stream
    c = HeaveCompensationEnv(episode_s=0.1)
    _, first = c.reset(seed=42)
    assert first["sea_seed"] == int(np.random.default_rng(42).integers(1, 2**31 - 1))
    # unseeded, the generator is made once from OS entropy and its seed is then fixed
    d = HeaveCompensationEnv(episode_s=0.1)
    seed = d.np_random_seed
    assert isinstance(seed, int) and seed >= 0
    generator = d.np_random
    assert d.np_random_seed == seed and d.np_random is generator
    d.reset()
    assert d.np_random is generator and d.np_random_seed == seed
    # a generator set from outside has an unknown seed, -1
    d.np_random = np.random.default_rng(3)
    assert d.np_random_seed == -1
    # seeds gymnasium refuses
    with pytest.raises(ValueError):
        d.reset(seed=-1)
    with pytest.raises(TypeError):
        d.reset(seed=1.5)


def test_with_gymnasium_reset_goes_through_gymnasium_env(tmp_path):
    # a stand-in gymnasium package (the real one is not in Debian) whose Env records the
    # seed its reset gets: the env subclasses it and seeds through super().reset
    fake = tmp_path / "gymnasium"
    (fake / "spaces").mkdir(parents=True)
    (fake / "__init__.py").write_text(
        "import numpy as np\n"
        "from gymnasium import spaces\n"
        "class Env:\n"
        "    seeds = []\n"
        "    _np_random = None\n"
        "    def reset(self, *, seed=None, options=None):\n"
        "        Env.seeds.append(seed)\n"
        "        if seed is not None:\n"
        "            self._np_random = np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))\n"
        "    @property\n"
        "    def np_random(self):\n"
        "        if self._np_random is None:\n"
        "            self._np_random = np.random.default_rng()\n"
        "        return self._np_random\n")
    (fake / "spaces" / "__init__.py").write_text(
        "def Box(*args, **kwargs):\n"
        "    from heavesim.envs.spaces import Box as HeaveSimBox\n"
        "    return HeaveSimBox(*args, **kwargs)\n")
    env = dict(os.environ, PYTHONPATH=f"{tmp_path}{os.pathsep}{os.environ.get('PYTHONPATH', '')}")
    code = ("import gymnasium, heavesim.envs\n"
            "e = heavesim.envs.HeaveCompensationEnv(episode_s=0.1)\n"
            "assert isinstance(e, gymnasium.Env)\n"
            "_, info = e.reset(seed=7)\n"
            "e.reset()\n"
            "print(gymnasium.Env.seeds, info['sea_seed'])\n")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    seeds, sea = out.stdout.split("] ")
    assert seeds + "]" == "[7, None]"
    assert int(sea) == int(np.random.default_rng(7).integers(1, 2**31 - 1))


def test_action_shape_is_checked(env):
    env.reset(seed=5)
    for bad in (np.zeros(2), np.zeros((1, 1)), np.float64(0.1), [0.1, 0.2]):
        with pytest.raises(ValueError, match=r"shape \(1,\)"):
            env.step(bad)
    env.step([0.1])  # a list of the box's shape is an action
    env.step(np.zeros(1, dtype=np.float32))


def test_metadata_and_render_modes():
    assert HeaveCompensationEnv.metadata["render_modes"] == ["rgb_array"]
    e = HeaveCompensationEnv(episode_s=0.2)
    assert e.metadata["render_fps"] == pytest.approx(1.0 / e.model.control_period_s)
    with pytest.raises(ValueError, match="off-screen"):
        HeaveCompensationEnv(episode_s=0.2, render_mode="human")
    with pytest.raises(ValueError, match="rgb_array"):
        HeaveCompensationEnv(episode_s=0.2, render_mode="ansi")


def test_no_display_is_named_when_human_is_asked():
    code = ("import heavesim.envs as e\n"
            "try:\n"
            "    e.HeaveCompensationEnv(episode_s=0.1, render_mode='human')\n"
            "except ValueError as x:\n"
            "    print(x)\n")
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
    assert "no display" in out.stdout and "rgb_array" in out.stdout, out.stdout + out.stderr


def test_rgb_array_frames_from_the_osmesa_renderer():
    e = HeaveCompensationEnv(episode_s=1.0, render_mode="rgb_array", render_size=(320, 180))
    e.reset(seed=3)
    first = e.render()
    assert first.dtype == np.uint8 and first.shape == (180, 320, 3)
    # a picture: sky above, sea below, not one colour
    assert first.std() > 10 and not np.array_equal(first[5], first[-5])
    for _ in range(40):
        e.step(np.zeros(1))
    later = e.render()
    assert later.shape == first.shape and not np.array_equal(first, later)  # the sea moved
    # a new episode (a new Model, a new sea) renders with the same renderer
    e.reset(seed=4)
    assert e.render().shape == (180, 320, 3)
    # the same state, the same frame
    e2 = HeaveCompensationEnv(episode_s=1.0, render_mode="rgb_array", render_size=(320, 180))
    e2.reset(seed=4)
    assert np.array_equal(e.render(), e2.render())


def test_vector_env_is_its_envs_stepped_alone():
    from heavesim.envs import HeaveCompensationVectorEnv

    vec = HeaveCompensationVectorEnv(num_envs=3, episode_s=0.3)
    assert vec.action_space.shape == (3, 1) and vec.observation_space.shape == (3, 5)
    obs, infos = vec.reset(seed=10)
    alone = [HeaveCompensationEnv(episode_s=0.3) for _ in range(3)]
    alone_obs = [a.reset(seed=10 + i)[0] for i, a in enumerate(alone)]
    assert np.array_equal(obs, np.stack(alone_obs))
    assert list(infos["sea_seed"]) == [a.model.seed for a in alone]
    rng = np.random.default_rng(0)
    for k in range(29):
        actions = rng.uniform(-0.3, 0.3, size=(3, 1))
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        for i, a in enumerate(alone):
            o, r, te, tr, _ = a.step(actions[i])
            assert np.array_equal(obs[i], o) and rewards[i] == r and (terminated[i], truncated[i]) == (te, tr)
    assert truncated.all()  # 0.3 s: the episode's end
    # next-step autoreset: the step after the end resets, its action ignored
    obs, rewards, terminated, truncated, infos = vec.step(np.zeros((3, 1)))
    assert not terminated.any() and not truncated.any() and not rewards.any()
    assert all(env.data.step_count == env.model.control_every for env in vec.envs)
    with pytest.raises(ValueError, match=r"shape \(3, 1\)"):
        vec.step(np.zeros(3))
