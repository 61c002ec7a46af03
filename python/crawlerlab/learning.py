# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Learning through CrawlerLab's runner: what `crawlerlab-cli learn` does, from Python, with the learning curves."""
import json
import os

from . import _crawlerlab
from .planning import _TableResult
from .world import World


class Curves:
    """One entry per step (state, action, reward, moving_average, epsilon, residual) and per episode
    (episode_return, episode_length), as NumPy arrays: the columns of docs/step-log.md."""

    def __init__(self, data):
        for key, value in data.items():
            setattr(self, key, value)


class LearnResult(_TableResult):
    """learn(): what the agent believes at the end (values, policy, ties, q, cycle), steps, episodes,
    total_reward, and the curves."""

    def __init__(self, data, rows, cols, q, curves, has_model):
        super().__init__(data, rows, cols)
        self.steps = data["steps"]
        self.episodes = data["episodes"]
        self.total_reward = data["total_reward"]
        #: Q(s, a) as rows x cols x 4, or None for an agent that has no Q.
        self.q = None if q is None else q.reshape(rows, cols, 4)
        self.curves = Curves(curves)
        if not has_model:
            self.cycle = None  # a robot's cycle has no rewards to measure it by

    def __repr__(self):
        return f"<LearnResult {self.steps} steps, {self.episodes} episodes, total reward {self.total_reward:.3f}>"


def learn(spec, algorithm="valueiteration", *, steps=None, episodes=None, seed=1, episode_step_limit=None,
          window=50, environment=None, **parameters):
    """`crawlerlab-cli learn SPEC --algorithm ALGORITHM`: the agent learns on the environment through the runner.

    algorithm: a plugin id ("valueiteration", "qlearning", "sarsa", ...), a plugin file, or a Python agent's .py
    file. steps (1000 by default) or episodes; seed seeds agent and environment. parameters are the agent's
    (gamma=0.9, epsilon=0.1, ...; a .py agent's own), environment={...} the environment plugin's. A run a plugin
    stops raises crawlerlab.RunStopped with the message the CLI prints (for a Python agent, the traceback).
    """
    world = spec if isinstance(spec, World) else None
    spec_text = "gridworld" if world is not None else str(spec)
    if isinstance(algorithm, os.PathLike):
        algorithm = os.fspath(algorithm)
    result = _crawlerlab.learn(spec_text, dict(environment or {}), world.to_json() if world else None,
                               str(algorithm), parameters, steps, episodes, seed, episode_step_limit, window)
    data = json.loads(result["json"])
    rows, cols = len(data["values"]), len(data["values"][0])
    return LearnResult(data, rows, cols, result["q"], result["curves"], result["has_model"])
