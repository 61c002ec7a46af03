# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Gymnasium, when it is importable: its Env as the environments' base class and its Discrete space; otherwise a
plain base with the same API and crawlerlab.spaces.Discrete. Debian 12 has no gymnasium package, so crawlerlab
works without it; installed (pip install gymnasium), the environments are gymnasium.Env subclasses and are
registered with it (register_with_gymnasium)."""
try:
    import gymnasium
except ImportError:  # crawlerlab needs nothing of it
    gymnasium = None

if gymnasium is not None:
    EnvBase = gymnasium.Env
    from gymnasium.spaces import Discrete
else:
    from .spaces import Discrete

    class EnvBase:
        """What gymnasium.Env gives its subclasses that the environments use: metadata, render_mode, spec,
        np_random (made on first use, reset by reset(seed=...)), unwrapped, close(), and `with` support."""

        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        _np_random = None
        _np_random_seed = None

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._seed_np_random(seed)

        def _seed_np_random(self, seed=None):
            import numpy as np

            if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
                raise ValueError(f"the seed must be a non-negative int, not {seed!r}")
            sequence = np.random.SeedSequence(seed)
            self._np_random = np.random.Generator(np.random.PCG64(sequence))
            self._np_random_seed = sequence.entropy

        @property
        def np_random(self):
            if self._np_random is None:
                self._seed_np_random()
            return self._np_random

        @property
        def np_random_seed(self):
            if self._np_random_seed is None:
                self._seed_np_random()
            return self._np_random_seed

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass

        def __enter__(self):
            return self

        def __exit__(self, *args):
            self.close()
            return False

        def __str__(self):
            return f"<{type(self).__name__} instance>"


def register_with_gymnasium(ids):
    """Registers each (id, keyword arguments) with gymnasium, when it is importable; returns the ids registered."""
    if gymnasium is None:
        return []
    done = []
    for env_id, kwargs in ids:
        if env_id not in gymnasium.envs.registry:
            gymnasium.register(id=env_id, entry_point="crawlerlab.env:CrawlerLabEnv", kwargs=kwargs)
        done.append(env_id)
    return done
