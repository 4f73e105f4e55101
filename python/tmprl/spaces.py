"""The spaces of tmprl's environments: gymnasium.spaces.Discrete and Box when gymnasium is
importable, else small stand-ins with the same .n / .low, .high, .shape, .dtype, and .sample(),
.contains() and .seed()."""

import random

try:  # pragma: no cover - depends on what is installed
    from gymnasium.spaces import Discrete  # noqa: F401
except ImportError:

    class Discrete:
        """{0, 1, ..., n - 1}."""

        def __init__(self, n, seed=None):
            self.n = int(n)
            self._rng = random.Random(seed)

        def seed(self, seed=None):
            self._rng = random.Random(seed)
            return [seed]

        def sample(self, mask=None):
            """A uniform element; with `mask` (a sequence of 0/1 per element), among those allowed."""
            if mask is None:
                return self._rng.randrange(self.n)
            allowed = [i for i in range(self.n) if mask[i]]
            if not allowed:
                raise ValueError("the mask allows no element")
            return self._rng.choice(allowed)

        def contains(self, x):
            try:
                return 0 <= int(x) < self.n and int(x) == x
            except (TypeError, ValueError):
                return False

        __contains__ = contains

        def __repr__(self):
            return f"Discrete({self.n})"


try:  # pragma: no cover - depends on what is installed
    from gymnasium.spaces import Box  # noqa: F401
except ImportError:
    import numpy as _np

    class Box:
        """A box in R^n: `low` <= x <= `high` elementwise, of `shape` and `dtype` (float32)."""

        def __init__(self, low, high, shape=None, dtype=_np.float32, seed=None):
            self.dtype = _np.dtype(dtype)
            if shape is None:
                shape = _np.broadcast(_np.asarray(low), _np.asarray(high)).shape
            self.shape = tuple(shape)
            self.low = _np.broadcast_to(_np.asarray(low, dtype=self.dtype), self.shape).copy()
            self.high = _np.broadcast_to(_np.asarray(high, dtype=self.dtype), self.shape).copy()
            self._rng = _np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = _np.random.default_rng(seed)
            return [seed]

        def sample(self):
            """Uniform in the box where it is bounded; normal where a side is infinite."""
            lo, hi = self.low.astype(_np.float64), self.high.astype(_np.float64)
            bounded = _np.isfinite(lo) & _np.isfinite(hi)
            x = self._rng.normal(size=self.shape)
            x[bounded] = self._rng.uniform(lo[bounded], hi[bounded])
            return x.astype(self.dtype)

        def contains(self, x):
            x = _np.asarray(x)
            return x.shape == self.shape and bool(_np.all(x >= self.low) and _np.all(x <= self.high))

        __contains__ = contains

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


try:  # pragma: no cover - depends on what is installed
    from gymnasium.spaces import MultiDiscrete  # noqa: F401
except ImportError:
    import numpy as _np

    class MultiDiscrete:
        """Independent Discrete(n_i) elements, as a batch of discrete actions is."""

        def __init__(self, nvec, seed=None):
            self.nvec = _np.asarray(nvec, dtype=_np.int64)
            self.shape = self.nvec.shape
            self.dtype = _np.dtype(_np.int64)
            self._rng = _np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = _np.random.default_rng(seed)
            return [seed]

        def sample(self):
            return (self._rng.random(self.shape) * self.nvec).astype(_np.int64)

        def contains(self, x):
            x = _np.asarray(x)
            return x.shape == self.shape and bool(_np.all((x >= 0) & (x < self.nvec)))

        __contains__ = contains

        def __repr__(self):
            return f"MultiDiscrete({self.nvec.tolist()})"
