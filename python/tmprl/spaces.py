"""Discrete spaces for TaskEnv: gymnasium.spaces.Discrete when gymnasium is importable, else a
small stand-in with the same .n, .sample(), .contains() and .seed()."""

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
