# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""With gymnasium importable, the environments subclass gymnasium.Env, use its Discrete, and are registered.

Debian 12 has no gymnasium, so the test gives a child Python a stand-in with exactly the API crawlerlab uses
(gymnasium.Env, gymnasium.spaces.Discrete, gymnasium.register, gymnasium.envs.registry, as documented) and checks
what crawlerlab did with it; without gymnasium, crawlerlab must not need it.
"""
import subprocess
import sys
import textwrap

import crawlerlab

STAND_IN = textwrap.dedent('''
    import sys, types
    gymnasium = types.ModuleType("gymnasium")
    spaces = types.ModuleType("gymnasium.spaces")
    envs = types.ModuleType("gymnasium.envs")
    class Env:
        metadata = {"render_modes": []}
        render_mode = None
        spec = None
        _np_random = None
        def reset(self, *, seed=None, options=None):
            import numpy as np
            if seed is not None:
                self._np_random = np.random.default_rng(seed)
                self._np_random_seed = seed
        @property
        def np_random(self):
            import numpy as np
            if self._np_random is None:
                self._np_random = np.random.default_rng()
            return self._np_random
    class Discrete:
        def __init__(self, n, seed=None, start=0):
            self.n, self.start = n, start
        def contains(self, x):
            return isinstance(x, int) and self.start <= x < self.start + self.n
    registered = {}
    def register(id, entry_point, kwargs=None, **rest):
        registered[id] = (entry_point, kwargs)
    gymnasium.Env, gymnasium.register, gymnasium.spaces, gymnasium.envs = Env, register, spaces, envs
    spaces.Discrete = Discrete
    envs.registry = registered
    sys.modules.update({"gymnasium": gymnasium, "gymnasium.spaces": spaces, "gymnasium.envs": envs})
''')


def run_child(code):
    return subprocess.run([sys.executable, "-c", STAND_IN + textwrap.dedent(code)], capture_output=True, text=True)


def test_with_gymnasium_the_environments_are_its_envs_and_registered():
    result = run_child('''
        import crawlerlab, gymnasium
        env = crawlerlab.make("preset:cliff")
        assert isinstance(env, gymnasium.Env) and isinstance(env.action_space, gymnasium.spaces.Discrete)
        entry, kwargs = gymnasium.envs.registry["CrawlerLab/cliff-v0"]
        assert entry == "crawlerlab.env:CrawlerLabEnv" and kwargs == {"spec": "preset:cliff"}
        assert "CrawlerLab/crawler-carpet-v0" in gymnasium.envs.registry
        assert "CrawlerLab/serial-crawler-v0" in gymnasium.envs.registry
        assert len(crawlerlab.GYMNASIUM_IDS) == len(gymnasium.envs.registry)
        observation, info = env.reset(seed=3)
        assert env.step(0)[0] == 24
        print("ok")
    ''')
    assert result.stdout.strip() == "ok", result.stderr


def test_without_gymnasium_crawlerlab_keeps_the_same_api():
    assert crawlerlab.GYMNASIUM_IDS == []
    env = crawlerlab.make("preset:cliff")
    assert type(env).__mro__[1].__module__ == "crawlerlab._gymnasium"
    assert env.reset(seed=3)[0] == 36 and env.step(0)[0] == 24
