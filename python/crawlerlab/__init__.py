# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""CrawlerLab from Python (docs/python.md).

    import crawlerlab
    env = crawlerlab.make("preset:cliff")              # Gymnasium's Env API: reset(), step(), spaces, render()
    plan = crawlerlab.solve("preset:flat", gamma=0.95)  # value iteration: plan.values, plan.policy, plan.cycle
    run = crawlerlab.learn("preset:cliff", "my_agent.py", episodes=500)   # a Python agent through the runner

make() and solve() take the command line's spellings: "preset:NAME", a world file, "crawler", "crawler:rough",
"crawler:carpet|table|snow|cs188", or an environment plugin's id such as "serial-crawler".
"""
from . import _crawlerlab

try:  # the build tree's plugins; an installed crawlerlab finds its own beside libcrawlerlab-sdk
    from ._build_tree import PLUGIN_FOLDERS as _BUILD_TREE_PLUGINS

    _crawlerlab.set_plugin_folders(_BUILD_TREE_PLUGINS)
except ImportError:
    pass

from ._actions import ACTION_NAMES, DOWN, LEFT, RIGHT, UP
from ._crawlerlab import RunStopped
from ._gymnasium import gymnasium as _gymnasium, register_with_gymnasium as _register
from .env import CrawlerLabEnv
from .learning import LearnResult, learn
from .planning import PlanResult, evaluate, solve
from .world import World, presets

__all__ = ["ACTION_NAMES", "UP", "DOWN", "LEFT", "RIGHT", "CrawlerLabEnv", "LearnResult", "PlanResult", "RunStopped",
           "World", "evaluate", "learn", "make", "plugins", "presets", "solve"]


def make(spec="preset:flat", **parameters):
    """The environment `spec` names, with Gymnasium's Env API (crawlerlab.CrawlerLabEnv): the CLI's WORLD
    spellings or a World; max_episode_steps=, render_mode=, and the plugin's own parameters."""
    return CrawlerLabEnv(spec, **parameters)


def plugins():
    """Every plugin file found: id, kind, name, version, file, status ("loaded" or "failed") and reason."""
    return list(_crawlerlab.plugins())


def _gymnasium_ids():
    ids = [(f"CrawlerLab/{name}-v0", {"spec": f"preset:{name}"}) for name in presets()]
    ids += [(f"CrawlerLab/crawler-{surface}-v0", {"spec": f"crawler:{surface}"})
            for surface in ("flat", "rough", "carpet", "table", "snow", "cs188")]
    ids += [("CrawlerLab/serial-crawler-v0", {"spec": "serial-crawler"}), ("CrawlerLab/World-v0", {})]
    return ids


#: The ids registered with gymnasium (gymnasium.make("CrawlerLab/cliff-v0")); empty without gymnasium.
GYMNASIUM_IDS = _register(_gymnasium_ids()) if _gymnasium is not None else []
