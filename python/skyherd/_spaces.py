"""Gymnasium's Env and Box, for machines without Gymnasium.

skyherd.env uses gymnasium.Env and gymnasium.spaces.Box when Gymnasium is
importable. Where it is not (it is not packaged in Debian 12), these stand in
with the same API and semantics for what HerdingEnv uses: Env's np_random,
reset(seed=...) seeding, unwrapped, close and the context manager; Box's
shape, dtype, low, high, contains, sample and seed (the same distributions:
uniform where bounded on both sides, exponential on one side, normal on
none).
"""

import numpy as np


def np_random(seed=None):
    """A generator as gymnasium.utils.seeding.np_random makes it: PCG64 from
    a SeedSequence of seed (fresh entropy when None). Returns (rng, seed)."""
    if seed is not None and not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise ValueError(f"seed must be a non-negative integer or None, got {seed!r}")
    seq = np.random.SeedSequence(seed)
    return np.random.Generator(np.random.PCG64(seq)), seq.entropy


class Env:
    """gymnasium.Env's interface."""

    metadata = {"render_modes": []}
    render_mode = None
    spec = None
    observation_space = None
    action_space = None
    _np_random = None

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random, _ = np_random()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    def reset(self, *, seed=None, options=None):
        if seed is not None:
            self._np_random, _ = np_random(seed)

    def step(self, action):
        raise NotImplementedError

    def render(self):
        raise NotImplementedError

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    def __enter__(self):
        return self

    def __exit__(self, *args):
        self.close()
        return False


class Box:
    """gymnasium.spaces.Box: an n-dimensional box [low, high]."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.shape(low) else np.shape(high)
        self.shape = tuple(int(d) for d in shape)
        self.low = np.full(self.shape, low, dtype=self.dtype) if np.isscalar(low) else np.asarray(low, self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype) if np.isscalar(high) else np.asarray(high, self.dtype)
        if self.low.shape != self.shape or self.high.shape != self.shape:
            raise ValueError("low and high must have the box's shape")
        self.bounded_below = -np.inf < self.low
        self.bounded_above = np.inf > self.high
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random, s = np_random(seed)
        return [s]

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self):
        high = self.high if self.dtype.kind == "f" else self.high.astype("int64") + 1
        out = np.empty(self.shape)
        unbounded = ~self.bounded_below & ~self.bounded_above
        upp = ~self.bounded_below & self.bounded_above
        low = self.bounded_below & ~self.bounded_above
        both = self.bounded_below & self.bounded_above
        rng = self.np_random
        out[unbounded] = rng.normal(size=unbounded[unbounded].shape)
        out[low] = rng.exponential(size=low[low].shape) + self.low[low]
        out[upp] = -rng.exponential(size=upp[upp].shape) + high[upp]
        out[both] = rng.uniform(low=self.low[both], high=high[both], size=both[both].shape)
        if self.dtype.kind == "i":
            out = np.floor(out)
        return out.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(
            np.can_cast(x.dtype, self.dtype)
            and x.shape == self.shape
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    def __contains__(self, x):
        return self.contains(x)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
