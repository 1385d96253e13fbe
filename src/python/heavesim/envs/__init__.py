"""Gymnasium-style environments on HeaveSim (gymnasium itself is optional): the env
HeaveCompensationEnv, its batch form HeaveCompensationVectorEnv, and Box. Where
gymnasium is installed, HeaveCompensationEnv is registered as ENV_ID, so that
gymnasium.make("heavesim/HeaveCompensation-v0") makes one."""

from heavesim.envs.heave_env import DEFAULT_SCENARIO, HeaveCompensationEnv, _gym
from heavesim.envs.spaces import Box
from heavesim.envs.vector import HeaveCompensationVectorEnv

__all__ = ["Box", "DEFAULT_SCENARIO", "ENV_ID", "HeaveCompensationEnv", "HeaveCompensationVectorEnv"]

ENV_ID = "heavesim/HeaveCompensation-v0"

if _gym is not None and hasattr(_gym, "register") and ENV_ID not in getattr(_gym, "registry", {}):
    _gym.register(id=ENV_ID, entry_point="heavesim.envs.heave_env:HeaveCompensationEnv")
