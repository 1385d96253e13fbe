"""With gymnasium installed: its env checker passes the env, and the env is registered.
Registered with ctest only where gymnasium can be imported (tests/python/CMakeLists.txt):
elsewhere it is not run, and ctest lists no such test."""

import gymnasium
import numpy as np
from gymnasium.utils.env_checker import check_env

import heavesim.envs
from heavesim.envs import ENV_ID, HeaveCompensationEnv


def test_env_checker_passes():
    check_env(HeaveCompensationEnv(episode_s=0.5), skip_render_check=True)
    check_env(HeaveCompensationEnv(episode_s=0.5, render_mode="rgb_array", render_size=(160, 90)))


def test_registered_and_made_by_id():
    assert ENV_ID in gymnasium.registry
    env = gymnasium.make(ENV_ID, episode_s=0.2)
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    assert isinstance(env.unwrapped, heavesim.envs.HeaveCompensationEnv)
    env.step(np.zeros(1))
