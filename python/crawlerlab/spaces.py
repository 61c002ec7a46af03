# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Discrete, Gymnasium's space of the integers start .. start + n - 1, for when gymnasium is not installed.

It behaves as gymnasium.spaces.Discrete documents (n, start, sample() with an int8 mask, contains(), seed());
with gymnasium importable, crawlerlab uses gymnasium's own class instead.
"""
import numpy as np


class Discrete:
    def __init__(self, n, seed=None, start=0):
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
            raise TypeError(f"Expects `n` to be an integer, actual dtype: {type(n)}")
        if n <= 0:
            raise ValueError(f"n (counts) have to be positive, actual value: {n}")
        self.n = np.int64(n)
        self.start = np.int64(start)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        """Seeds the space's sampler; returns [the seed used] (a fresh one from the OS when `seed` is None)."""
        sequence = np.random.SeedSequence(seed)
        self._np_random = np.random.Generator(np.random.PCG64(sequence))
        return [sequence.entropy]

    def sample(self, mask=None, probability=None):
        """A uniform element; with `mask` (int8, shape (n,), 1 = allowed) one of the allowed ones, or `start`
        when none is; with `probability` (float64, shape (n,), summing to 1) one drawn by those."""
        if mask is not None and probability is not None:
            raise ValueError("give a mask or a probability, not both")
        if mask is not None:
            mask = self._checked(mask, np.int8, "mask")
            if not np.all((mask == 0) | (mask == 1)):
                raise ValueError(f"the mask's values must be 0 or 1, got {mask}")
            allowed = np.flatnonzero(mask)
            if allowed.size == 0:
                return self.start
            return self.start + np.int64(self.np_random.choice(allowed))
        if probability is not None:
            probability = self._checked(probability, np.float64, "probability")
            if np.any(probability < 0) or not np.isclose(probability.sum(), 1):
                raise ValueError("the probabilities must be non-negative and sum to 1")
            return self.start + np.int64(self.np_random.choice(int(self.n), p=probability))
        return self.start + np.int64(self.np_random.integers(self.n))

    def _checked(self, array, dtype, name):
        if not isinstance(array, np.ndarray) or array.dtype != dtype or array.shape != (int(self.n),):
            raise ValueError(f"the {name} must be a numpy array of dtype {np.dtype(dtype)} and shape ({self.n},)")
        return array

    def contains(self, x):
        """Whether `x` (an int, a NumPy integer, or a 0-d integer array) is one of the space's elements."""
        if isinstance(x, bool):
            return False
        if isinstance(x, int):
            value = np.int64(x)
        elif isinstance(x, (np.generic, np.ndarray)) and np.issubdtype(x.dtype, np.integer) and x.shape == ():
            value = np.int64(x)
        else:
            return False
        return bool(self.start <= value < self.start + self.n)

    def __contains__(self, x):
        return self.contains(x)

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"
