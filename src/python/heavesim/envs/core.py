"""What gymnasium.Env provides to an environment, for where gymnasium is not installed
(it is not in Debian): the seeding contract of gymnasium.Env.reset, np_random and
np_random_seed, and gymnasium.utils.seeding.np_random, written to Gymnasium's
documentation (gymnasium/core.py, gymnasium/utils/seeding.py) so that an env behaves
the same with or without it."""

import numpy as np


def np_random(seed=None):
    """(generator, seed) as gymnasium.utils.seeding.np_random: a PCG64 generator on
    SeedSequence(seed), and the seed it was made from (the SeedSequence's entropy, drawn
    from the OS when seed is None). seed: None or a Python int >= 0."""
    if seed is not None and not (isinstance(seed, int) and not isinstance(seed, bool)):
        raise TypeError(f"Seed must be a python integer, actual type: {type(seed)}")
    if seed is not None and seed < 0:
        raise ValueError(f"Seed must be greater or equal to zero, actual value: {seed}")
    seed_seq = np.random.SeedSequence(seed)
    return np.random.Generator(np.random.PCG64(seed_seq)), seed_seq.entropy


class Env:
    """gymnasium.Env's seeding and defaults: reset(seed=s) reseeds np_random; np_random
    (and np_random_seed) made from OS entropy on first use if no seed came first; reading
    either never reseeds a generator that exists."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    _np_random = None
    _np_random_seed = None

    def reset(self, *, seed=None, options=None):
        """Reseeds np_random from `seed` (an int >= 0) when one is given, as gymnasium.Env.reset."""
        if seed is not None:
            self._np_random, self._np_random_seed = np_random(seed)

    @property
    def np_random(self):
        """The env's generator, made from OS entropy on first use if reset(seed=...) did not make it."""
        if self._np_random is None:
            self._np_random, self._np_random_seed = np_random()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value
        self._np_random_seed = -1  # a generator given from outside: its seed is not known

    @property
    def np_random_seed(self):
        """The seed np_random was made from (-1 for a generator set directly)."""
        if self._np_random_seed is None:
            self._np_random, self._np_random_seed = np_random()
        return self._np_random_seed

    @property
    def unwrapped(self):
        """The env itself (no wrappers here)."""
        return self

    def render(self):
        """None: an env without render modes draws nothing."""
        return None

    def close(self):
        """Nothing to free."""
