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
