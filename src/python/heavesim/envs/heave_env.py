"""HeaveCompensationEnv: learning active heave compensation on HeaveSim's whole plant
(barge in an irregular seeded sea, crane, rope, swinging load, PMSM drive), with the
API of a Gymnasium Env. The agent is the position loop: its action is the rope speed
command the drive's speed loop follows, and it sees what the position loop sees.

Episode: a JONSWAP sea with a new seed drawn from the env's generator at every reset
(reset(seed=s) makes the episodes that follow reproducible), episode_s long. Seeding
is Gymnasium's (super().reset(seed=seed); heavesim/envs/core.py without gymnasium):
np_random and np_random_seed as gymnasium.Env documents them, and reading them does
not reseed the generator nor change the next sea.

Timing: one env step is one control period T (10 ms). The drive runs on the command
of the last action for the whole period; the action chosen from the observation of
period k is applied from period k + 1 (one period of computation delay, as in a real
controller), because the observation is measured inside the step that applies it.

Action (Box, shape (1,), m/s of rope): action_mode "speed": the rope speed command W,
in [-speed_bound_mps, speed_bound_mps] (Formula 37, the scenario's control.speed_max_mps
and the drive's cap); "increment": its change from the last command, in
[-increment_bound_mps, increment_bound_mps]. Actions outside the box are clipped (and
penalised), and the host holds W inside the bounds as for every controller.

Observation (Box, shape (5,), float64), the position loop's input in rope units:
  0 tracking error l_ref(k) - l(k), m: the rope the load's set-point asks for (from
    the MRU and the load tracker, through the causal AR predictor) minus what the drum
    paid out (its encoder); the quantity to keep at zero
  1 the predicted reference rate (l_ref(k+1) - l_ref(k)) / T, m/s
  2 the drum's rope speed, m/s
  3 the last command W(k-1), m/s
  4 1.0 when the drive met its voltage or current limit in the last period, else 0.0
Values are clipped into the observation box (error +-error_limit_m, speeds +-20 m/s).

Reward per step: -(d / 1 m)^2, d = z_load - z* the compensation error of Formula 41 at
the end of the period, minus action_penalty * (excess / bound)^2 for an action outside
the action box by `excess`, minus termination_penalty once when the episode terminates.
Terminated: |tracking error| > error_limit_m, or the run's fault policy stopped it
(NaN, rope tension, energy) or the rope parted. Truncated: episode_s reached.

Rendering: render_mode="rgb_array" makes render() return the frame of the present
state, a uint8 array (height, width, 3), drawn off-screen by HeaveSim's own OSMesa
renderer (render/, through heavesim._render), as `heavesim run --render` draws a run;
metadata["render_fps"] is one frame per env step (1 / T). "human" is refused: HeaveSim
draws off-screen only and opens no window (show the rgb_array frames yourself).
"""

import math
import os

import numpy as np

import heavesim
from heavesim.envs import core as _core
from heavesim.envs.spaces import Box as _Box

try:  # subclass gymnasium.Env and use its Box where gymnasium is installed
    import gymnasium as _gym

    _Base = _gym.Env
    _BoxType = _gym.spaces.Box
except ImportError:  # not in Debian: the same API without it
    _gym = None
    _Base = _core.Env
    _BoxType = _Box

# Hs 2 m, Tp 8 s JONSWAP as scenarios/irregular/jonswap_hs2.yaml, with fewer components
# and directions so that an episode (and its passive pre-run) is quick
DEFAULT_SCENARIO = {
    "sea": {"model": "jonswap", "hs_m": 2.0, "tp_s": 8.0, "gamma": 3.3, "components": 16,
            "spreading_s": 10.0, "directions": 4, "heading_deg": 45.0},
    "rope": {"length_m": 25.0},
    # the built-in PI only lends its limits: the agent replaces it as the position loop
    "control": {"controller": "pi"},
    # causal: the agent gets no look at the future the oracle would preview
    "predict": {"mode": "ar"},
}


RENDER_MODES = ("rgb_array",)


def _check_render_mode(render_mode):
    if render_mode is None or render_mode in RENDER_MODES:
        return
    if render_mode == "human":
        display = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
        where = "" if display else " (and this process has no display: DISPLAY and WAYLAND_DISPLAY are unset)"
        raise ValueError("render_mode='human' is not offered: HeaveSim renders off-screen (OSMesa) and opens no "
                         f"window{where}; use render_mode='rgb_array' and show the frames it returns")
    raise ValueError(f"render_mode is None or one of {list(RENDER_MODES)}, got {render_mode!r}")


class HeaveCompensationEnv(_Base):
    """Active heave compensation as a Gymnasium environment: the agent is the drive's
    position loop (the module's docstring has the action, observation, reward and
    termination). Works with gymnasium (it subclasses gymnasium.Env) or without it."""

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 100}
    render_mode = None
    spec = None

    def __init__(self, scenario=None, overrides=None, episode_s=20.0, action_mode="speed",
                 error_limit_m=2.0, action_penalty=1.0, termination_penalty=100.0, base_dir=None,
                 render_mode=None, render_size=(640, 360), camera="side"):
        _check_render_mode(render_mode)
        self.render_mode = render_mode
        self._render_size = (int(render_size[0]), int(render_size[1]))
        self._camera = camera
        self._renderer = None
        if action_mode not in ("speed", "increment"):
            raise ValueError(f"action_mode is 'speed' or 'increment', got {action_mode!r}")
        if not episode_s > 0:
            raise ValueError(f"episode_s must be > 0, got {episode_s}")
        self._scenario = dict(DEFAULT_SCENARIO if scenario is None else scenario)
        self._scenario["duration_s"] = float(episode_s)
        self._overrides = dict(overrides or {})
        self._base_dir = base_dir
        self.action_mode = action_mode
        self.error_limit_m = float(error_limit_m)
        self.action_penalty = float(action_penalty)
        self.termination_penalty = float(termination_penalty)
        # the position loop: the action's command, held and read by C++ without the GIL
        # (so that step_many's threads do not queue for it), and the loop's last input
        self._loop = heavesim.HeldCommand()
        self.model = self._compile(seed=1)  # the spaces' bounds; validates the scenario now
        self.data = None
        r = self.model.rope_per_motor_rad
        bound = self.model.speed_bound_mps if action_mode == "speed" else self.model.increment_bound_mps
        self._action_bound = bound
        self.action_space = _BoxType(-bound, bound, shape=(1,), dtype=np.float64)
        speed = 20.0
        self.observation_space = _BoxType(
            np.array([-self.error_limit_m, -speed, -speed, -self.model.speed_bound_mps, 0.0]),
            np.array([self.error_limit_m, speed, speed, self.model.speed_bound_mps, 1.0]),
            shape=(5,), dtype=np.float64)
        self._r = r
        # one frame per env step
        self.metadata = dict(type(self).metadata, render_fps=1.0 / self.model.control_period_s)

    def _compile(self, seed):
        scenario = dict(self._scenario, seed=int(seed))
        return heavesim.Model.from_dict(scenario, overrides=self._overrides, controller=self._loop,
                                        base_dir=self._base_dir)

    def _observation(self):
        inp = self._loop
        r, ref = self._r, inp.reference_rad
        rate = (ref[1] - ref[0]) / inp.period_s if len(ref) > 1 else 0.0
        obs = np.array([(ref[0] - inp.motor_angle_rad) * r, rate * r, inp.motor_speed_rad_s * r,
                        inp.previous_command_rad_s * r, 1.0 if inp.drive_saturated else 0.0])
        return np.clip(obs, self.observation_space.low, self.observation_space.high)

    def _info(self):
        return {"time_s": self.data.time_s, "sea_seed": self.model.seed,
                "load_error_m": self.data.sample()["load_error_m"], "rope_tension_N": self.data.rope_tension_N}

    def reset(self, *, seed=None, options=None):
        """A new episode on a newly seeded sea: (observation, info). seed reseeds the
        env's generator, which draws the sea's seed; options={"sea_seed": n} names the
        sea itself (evaluation on a fixed sea) without drawing from the generator."""
        # Gymnasium's seeding: a PCG64 on SeedSequence(seed), the same stream as
        # numpy's default_rng(seed); without a seed the generator goes on (or is made
        # from OS entropy the first time)
        super().reset(seed=seed)
        options = dict(options or {})
        unknown = set(options) - {"sea_seed"}
        if unknown:
            raise ValueError(f"reset: unknown options {sorted(unknown)} (known: sea_seed)")
        if "sea_seed" in options:
            sea_seed = int(options["sea_seed"])
        else:
            sea_seed = int(self.np_random.integers(1, 2**31 - 1))
        self.model = self._compile(sea_seed)
        self.data = heavesim.Data(self.model)
        self._loop.command_rad_s = 0.0
        # the first control period: the loop measures and holds the drum still
        heavesim.step(self.model, self.data, self.model.control_every)
        self._done = False
        return self._observation(), self._info()

    def step(self, action):
        """One control period: (observation, reward, terminated, truncated, info).
        action: shape (1,) (action_space.shape); another shape raises ValueError."""
        excess = self._apply_action(action)
        fault = None
        try:
            heavesim.step(self.model, self.data, self.model.control_every)
        except (heavesim.NumericalFault, heavesim.RopeParted) as e:
            fault = e.reason
        return self._finish_step(excess, fault)

    def _apply_action(self, action):
        """Checks `action` and hands its command to the position loop; returns how far
        it lies outside the action box (m/s)."""
        if self.data is None or self._done:
            raise RuntimeError("HeaveCompensationEnv.step: call reset() first (the episode is over)")
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self.action_space.shape:
            raise ValueError(f"action must have shape {self.action_space.shape} (action_space), got shape {a.shape}")
        a = float(a[0])
        if not math.isfinite(a):
            raise ValueError(f"action must be finite, got {a}")
        clipped = min(max(a, -self._action_bound), self._action_bound)
        command_mps = clipped if self.action_mode == "speed" else self._loop.previous_command_rad_s * self._r + clipped
        self._loop.command_rad_s = command_mps / self._r
        return abs(a - clipped)

    def _finish_step(self, excess, fault):
        """The step's (observation, reward, terminated, truncated, info) once the period
        has run; `fault` the reason the run stopped, or None."""
        obs = self._observation()
        info = self._info()
        d = info["load_error_m"]
        reward = -(d * d) - self.action_penalty * (excess / self._action_bound) ** 2
        terminated = fault is not None
        if abs((self._loop.reference_rad[0] - self._loop.motor_angle_rad) * self._r) > self.error_limit_m:
            terminated = True
        truncated = not terminated and self.data.step_count >= self.model.total_steps
        if terminated:
            reward -= self.termination_penalty
        if fault:
            info["fault"] = fault
        self._done = terminated or truncated
        return obs, float(reward), terminated, truncated, info

    def render(self):
        """The present frame for render_mode "rgb_array": uint8 (height, width, 3) from
        HeaveSim's OSMesa renderer; None when render_mode is None (as gymnasium.Env)."""
        if self.render_mode is None:
            return None
        if self.data is None:
            raise RuntimeError("HeaveCompensationEnv.render: call reset() first")
        if self._renderer is None:
            from heavesim import _render  # OSMesa is loaded only here

            self._renderer = _render.FrameRenderer(self.model, self._render_size[0], self._render_size[1], self._camera)
        return self._renderer.render(self.data)

    def close(self):
        """Drops the episode's Data and the renderer."""
        self.data = None
        self._renderer = None
