# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Every CrawlerLab environment plugin with Gymnasium's Env API (docs/python.md).

An observation is a state, row * cols + col, in a Discrete(rows * cols) space; an action is 0 up, 1 down, 2 left,
3 right in Discrete(4). A cell may not have all four (a grid's edge, the crawler's joint limits): info["action_mask"]
marks the available ones, as Gymnasium's masked sampling takes it (env.action_space.sample(info["action_mask"])),
and step() with an unavailable action raises ValueError.
"""
import numpy as np

from . import _crawlerlab
from ._actions import actions_of_mask
from ._gymnasium import Discrete, EnvBase
from .render import grid_image, grid_text
from .world import World

_UINT32 = 2 ** 32


def _read_only(array):
    array.flags.writeable = False
    return array


# A state's actions as Gymnasium's int8 mask and as a list, for each of the 16 sets of actions: made once, so a
# step costs no new array (the masks are read-only; the lists are copied out).
_MASKS = [_read_only(np.array([m >> a & 1 for a in range(4)], dtype=np.int8)) for m in range(16)]
_LISTS = [actions_of_mask(m) for m in range(16)]


def _environment_seed(seed):
    # The plugins take 32-bit seeds: a seed below 2^32 is passed as it is (reset(seed=7) steps as `--seed 7`),
    # a larger one through NumPy's SeedSequence.
    if seed < _UINT32:
        return int(seed)
    return int(np.random.SeedSequence(seed).generate_state(1)[0])


class CrawlerLabEnv(EnvBase):
    """One environment plugin's environment. crawlerlab.make(spec, **parameters) makes one.

    spec: the CLI's spellings ("preset:cliff", a world file, "crawler", "crawler:rough", "crawler:carpet"), an
    environment plugin's id ("serial-crawler", "gridworld"), or a World.
    max_episode_steps: truncated=True after that many steps of an episode; by default 10000 on a world with a
    terminal (as `crawlerlab-cli learn`) and never on the crawler, whose task does not end.
    render_mode: None, "rgb_array" (the grid, or the crawler's picture) or "ansi" (the grid as text).
    Other keyword arguments are the plugin's parameters (port="/tmp/crawler0" for serial-crawler, ...).
    """

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 4}

    def __init__(self, spec="preset:flat", *, max_episode_steps="default", render_mode=None, **parameters):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: expected None or one of {self.metadata['render_modes']}")
        world = spec if isinstance(spec, World) else None
        self._spec_text = "gridworld" if world is not None else str(spec)
        self._env = _crawlerlab.make_environment(self._spec_text, parameters, world.to_json() if world else None)
        self.rows, self.cols = self._env.rows, self._env.cols
        self.observation_space = Discrete(self.rows * self.cols)
        self.action_space = Discrete(4)
        self.render_mode = render_mode
        model = self._env.model()
        self._map = World(model).map if model is not None else ["." * self.cols] * self.rows
        self._episodic = any("T" in line for line in self._map)
        if max_episode_steps == "default":
            max_episode_steps = 10000 if self._episodic else None
        if max_episode_steps is not None and (isinstance(max_episode_steps, bool) or int(max_episode_steps) < 1):
            raise ValueError(f"max_episode_steps must be at least 1 or None, not {max_episode_steps!r}")
        self.max_episode_steps = None if max_episode_steps is None else int(max_episode_steps)
        self._state = None
        self._ended = False
        self._closed = False
        self._episode_steps = 0
        self._body_x = 0.0
        self._last_action = -1
        self.values = None

    # --- what it is -----------------------------------------------------------------------------------------

    @property
    def name(self):
        return self._env.name

    @property
    def plugin(self):
        """The id of the environment plugin behind it."""
        return self._env.plugin

    @property
    def world(self):
        """The environment's model as a World (a copy), or None for a robot, whose rewards are known only by trying."""
        model = self._env.model()
        return World(model) if model is not None else None

    def available_actions(self, state):
        """The actions of `state`, a list (empty in a terminal or a dead end)."""
        return list(_LISTS[self._env.available_actions(int(state))])

    def action_mask(self, state):
        """The actions of `state` as Gymnasium's int8 mask of shape (4,) (read-only)."""
        return _MASKS[self._env.available_actions(int(state))]

    def agent_info(self, seed=1):
        """What a Python agent's constructor gets as `info` in the python plugin: rows, cols, states, seed, and
        actions(state); for running the same Agent class in a loop of one's own."""
        from types import SimpleNamespace

        available = self._env.available_actions
        return SimpleNamespace(rows=self.rows, cols=self.cols, states=self.rows * self.cols, seed=seed,
                               actions=lambda state: list(_LISTS[available(state)]))

    # --- Gymnasium's API ------------------------------------------------------------------------------------

    def reset(self, *, seed=None, options=None):
        """Starts an episode: (observation, info). seed: reseeds the environment's randomness (slip, noise) and
        np_random; None keeps the stream going, or on the first reset draws a seed from the OS, as Gymnasium does."""
        self._check_open()
        if options:
            raise ValueError(f"reset(options=...): this environment takes no options, got {sorted(options)}")
        first = self._np_random is None
        super().reset(seed=seed)
        if seed is not None:
            self._env.seed(_environment_seed(seed))
        elif first:
            self._env.seed(int(self.np_random.integers(_UINT32)))
        self._state = self._env.reset()
        self._ended = False
        self._episode_steps = 0
        self._body_x = 0.0
        self._last_action = -1
        return self._state, self._info(self._state)

    def step(self, action):
        """(observation, reward, terminated, truncated, info). terminated: the episode ended in the MDP (a
        terminal cell, or a dead end, a cell without actions); truncated: the step limit cut it off."""
        self._check_open()
        if self._state is None:
            raise RuntimeError("call reset() before step()")
        if self._ended:
            raise RuntimeError("the episode has ended (terminated or truncated): call reset() before step()")
        if not self.action_space.contains(action):
            raise ValueError(f"step({action!r}): an action is an int in {self.action_space}")
        action = int(action)
        state = self._state
        next_state, reward, terminal = self._env.step(state, action)
        if self._env.animated:
            self._body_x += self._env.displacement(state, action)
        self._last_action = action
        self._episode_steps += 1
        dead_end = not terminal and self._env.available_actions(next_state) == 0
        terminated = bool(terminal or dead_end)
        truncated = bool(not terminated and self.max_episode_steps is not None
                         and self._episode_steps >= self.max_episode_steps)
        self._ended = terminated or truncated
        self._state = next_state
        info = self._info(next_state)
        if dead_end:
            info["dead_end"] = True
        return next_state, float(reward), terminated, truncated, info

    def render(self):
        """render_mode "rgb_array": an array of height x width x 3 (uint8): the grid (shaded by self.values, a
        rows x cols array, when set) or the crawler; "ansi": the grid as text; None: nothing."""
        if self.render_mode is None:
            return None
        if self.render_mode == "ansi":
            return grid_text(self._map, self._state)
        if self._env.animated:
            state = self._state if self._state is not None else 0
            return _crawlerlab.render_crawler(self._env, state, -1, self._body_x, 0.0, 480, 320, self.name)
        return grid_image(self._map, self._state, self.values)

    def close(self):
        """Lets go of the plugin's environment (the serial crawler closes its port); calling it again does nothing."""
        if not self._closed:
            self._closed = True
            self._env = None

    def _check_open(self):
        if self._closed:
            raise RuntimeError("the environment is closed")

    def _info(self, state):
        row, col = divmod(state, self.cols)
        return {"action_mask": self.action_mask(state), "row": row, "col": col}

    def __repr__(self):
        return f"<CrawlerLabEnv {self._spec_text!r} {self.rows}x{self.cols}>"
