"""Gymnasium's base classes and spaces when Gymnasium is installed, else the
few pieces of them that volohm's environments use, so that the module works
without it (Gymnasium is not packaged in Debian)."""

import numpy as np

try:
    import gymnasium as _gymnasium
    from gymnasium import spaces as _spaces
    from gymnasium.vector import AutoresetMode as _AutoresetMode
    from gymnasium.vector import VectorEnv as _VectorEnv

    HAVE_GYMNASIUM = True
    Env = _gymnasium.Env
    VectorEnv = _VectorEnv
    Discrete = _spaces.Discrete
    MultiDiscrete = _spaces.MultiDiscrete
    NEXT_STEP = _AutoresetMode.NEXT_STEP
except ImportError:  # pragma: no cover - exercised without Gymnasium
    HAVE_GYMNASIUM = False

    def _generator(seed):
        return np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed)))

    class Env:
        """The part of gymnasium.Env's contract volohm relies on."""

        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        _np_random = None

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random = _generator(None)
            return self._np_random

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random = _generator(seed)

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

    class VectorEnv:
        """The part of gymnasium.vector.VectorEnv's contract volohm relies on."""

        metadata = {}
        render_mode = None
        spec = None

        def close(self):
            pass

    class Discrete:
        def __init__(self, n, seed=None, start=0):
            self.n, self.start = int(n), int(start)
            self.dtype = np.dtype(np.int64)
            self.shape = ()
            self._rng = _generator(seed)

        def seed(self, seed=None):
            self._rng = _generator(seed)

        def sample(self):
            return np.int64(self.start + self._rng.integers(self.n))

        def contains(self, x):
            return (
                isinstance(x, (int, np.integer))
                and self.start <= int(x) < self.start + self.n
            )

        def __eq__(self, other):
            return (
                isinstance(other, Discrete)
                and (self.n, self.start) == (other.n, other.start)
            )

        def __repr__(self):
            return f"Discrete({self.n})"

    class MultiDiscrete:
        def __init__(self, nvec, seed=None):
            self.nvec = np.asarray(nvec, dtype=np.int64)
            self.dtype = np.dtype(np.int64)
            self.shape = self.nvec.shape
            self._rng = _generator(seed)

        def seed(self, seed=None):
            self._rng = _generator(seed)

        def sample(self):
            return self._rng.integers(self.nvec)

        def contains(self, x):
            x = np.asarray(x)
            return x.shape == self.shape and bool(
                np.all((x >= 0) & (x < self.nvec))
            )

        def __repr__(self):
            return f"MultiDiscrete({self.nvec})"

    NEXT_STEP = "NextStep"
