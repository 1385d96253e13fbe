"""HeaveCompensationVectorEnv: num_envs HeaveCompensationEnv stepped in one call of
heavesim.step_many (the GIL released, the physics on worker threads), with the batch
API of gymnasium's VectorEnv (gymnasium 1.x): reset(seed=...) -> (obs, infos) and
step(actions) -> (obs, rewards, terminations, truncations, infos), each a batch of
num_envs along the first axis, infos a dict of arrays.

Autoreset is gymnasium 1.x's default, "next step": the step after one where an env
terminated or was truncated resets that env (its action is ignored; it returns the
reset observation, reward 0 and neither flag). Each env is seeded as gymnasium seeds a
vector env: reset(seed=s) seeds env i with s + i.
"""

import numpy as np

import heavesim
from heavesim.envs.heave_env import HeaveCompensationEnv


class HeaveCompensationVectorEnv:
    """num_envs HeaveCompensationEnv (the same keyword arguments for each), stepped
    together by heavesim.step_many on `threads` worker threads."""

    metadata = {"render_modes": [], "autoreset_mode": "NextStep"}

    def __init__(self, num_envs=2, threads=2, **env_kwargs):
        if int(num_envs) < 1:
            raise ValueError(f"num_envs must be >= 1, got {num_envs}")
        if int(threads) < 1:
            raise ValueError(f"threads must be >= 1, got {threads}")
        self.num_envs = int(num_envs)
        self.threads = int(threads)
        self.envs = [HeaveCompensationEnv(**env_kwargs) for _ in range(self.num_envs)]
        first = self.envs[0]
        self.single_action_space = first.action_space
        self.single_observation_space = first.observation_space
        self._box = type(first.action_space)
        self.action_space = self._batched(first.action_space)
        self.observation_space = self._batched(first.observation_space)
        self._needs_reset = np.zeros(self.num_envs, dtype=bool)
        self._started = False

    def _batched(self, space):
        low = np.broadcast_to(space.low, (self.num_envs,) + space.shape)
        high = np.broadcast_to(space.high, (self.num_envs,) + space.shape)
        return self._box(low, high, shape=(self.num_envs,) + space.shape, dtype=space.dtype)

    @staticmethod
    def _stack_infos(infos):
        keys = sorted({k for info in infos for k in info})
        return {k: np.array([info.get(k) for info in infos], dtype=object if k == "fault" else None) for k in keys}

    def reset(self, *, seed=None, options=None):
        """Resets every env: (observations (num_envs, 5), infos). seed: an int (env i
        gets seed + i), a list of num_envs seeds (or None), or None."""
        if seed is None or isinstance(seed, int):
            seeds = [None if seed is None else seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"reset: {len(seeds)} seeds for {self.num_envs} envs")
        results = [env.reset(seed=s, options=options) for env, s in zip(self.envs, seeds)]
        self._needs_reset[:] = False
        self._started = True
        return np.stack([r[0] for r in results]), self._stack_infos([r[1] for r in results])

    def step(self, actions):
        """One control period of every env: (observations, rewards, terminations,
        truncations, infos). actions: shape (num_envs, 1); another shape raises ValueError."""
        if not self._started:
            raise RuntimeError("HeaveCompensationVectorEnv.step: call reset() first")
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != self.action_space.shape:
            raise ValueError(f"actions must have shape {self.action_space.shape}, got shape {a.shape}")
        stepping = [i for i in range(self.num_envs) if not self._needs_reset[i]]
        excess = {i: self.envs[i]._apply_action(a[i]) for i in stepping}
        faults = heavesim.step_many([self.envs[i].model for i in stepping], [self.envs[i].data for i in stepping],
                                    self.envs[0].model.control_every, threads=self.threads) if stepping else []
        obs = np.empty(self.observation_space.shape)
        rewards = np.zeros(self.num_envs)
        terminations = np.zeros(self.num_envs, dtype=bool)
        truncations = np.zeros(self.num_envs, dtype=bool)
        infos = [None] * self.num_envs
        for i, fault in zip(stepping, faults):
            obs[i], rewards[i], terminations[i], truncations[i], infos[i] = self.envs[i]._finish_step(excess[i], fault)
        for i in range(self.num_envs):
            if self._needs_reset[i]:
                obs[i], infos[i] = self.envs[i].reset()
        self._needs_reset = terminations | truncations
        return obs, rewards, terminations, truncations, self._stack_infos(infos)

    def close(self):
        """Closes every env."""
        for env in self.envs:
            env.close()
