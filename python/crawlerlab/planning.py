# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Value iteration and policy evaluation on a known world: the numbers of `crawlerlab-cli solve` and `evaluate`.

Both run CrawlerLab's planner (sdk/planning.h) and read its answer in the JSON the CLI prints with --json, so a
value here is the CLI's value exactly.
"""
import json

import numpy as np

from . import _crawlerlab
from ._actions import ACTION_NAMES, action_number
from .world import World


class _TableResult:
    """What a planner or a learner ends with, as arrays of rows x cols."""

    def __init__(self, data, rows, cols):
        self.json = data
        self.rows, self.cols = rows, cols
        #: V(s) as rows x cols; NaN for walls (and for a value that is no longer finite).
        self.values = np.array([[np.nan if v is None else v for v in row] for row in data["values"]], dtype=float)
        #: The greedy action of each cell (the first tied one in the order up, down, left, right); -1 for none.
        self.policy = np.array([[-1 if a is None else ACTION_NAMES.index(a) for a in row] for row in data["policy"]],
                               dtype=int)
        #: Every tied greedy action of each cell: rows x cols lists.
        self.ties = [[[ACTION_NAMES.index(a) for a in cell] for cell in row] for row in data["ties"]]
        #: The greedy policy's cycle from the start: states, actions, length, lead_in, total/average reward.
        self.cycle = data.get("cycle")


class PlanResult(_TableResult):
    """solve() or evaluate(): values, policy, ties, cycle, and sweeps, residual, span, stop."""

    def __init__(self, data, rows, cols):
        super().__init__(data, rows, cols)
        self.sweeps = data["sweeps"]
        self.residual = data["residual"]
        self.span = data["span"]
        #: "converged", "max-sweeps", "diverging" or "overflow"
        self.stop = data["stop"]

    def __repr__(self):
        return f"<PlanResult {self.stop} after {self.sweeps} sweeps, residual {self.residual:.3g}>"


def world_of(spec):
    """The World a spec names: a World itself, or what crawlerlab.make(spec) would model."""
    if isinstance(spec, World):
        return spec
    model = _crawlerlab.make_environment(str(spec), {}).model()
    if model is None:
        raise ValueError(f"{spec} has no model to plan with (a robot's rewards are known only by trying)")
    return World(model)


def _plan(spec, gamma, theta, sweep, max_sweeps, backup, policy=None):
    world = world_of(spec)
    text = _crawlerlab.plan(world.to_json(), float(gamma), float(theta), sweep, int(max_sweeps), backup, policy)
    return PlanResult(json.loads(text), world.rows, world.cols)


def solve(spec, gamma=0.9, theta=1e-4, *, sweep="sync", max_sweeps=100000):
    """Value iteration as `crawlerlab-cli solve WORLD --gamma G --theta T` (sweep "sync" or "inplace").

    `spec` is a World or anything crawlerlab.make() takes ("preset:flat", a world file, "crawler:rough", ...).
    """
    return _plan(spec, gamma, theta, sweep, max_sweeps, "optimal")


def evaluate(spec, policy="random", gamma=0.9, theta=1e-4, *, sweep="sync", max_sweeps=100000):
    """Policy evaluation as `crawlerlab-cli evaluate`: policy "random" (the equiprobable policy over each cell's
    actions), or a rows x cols array of actions (0..3, names, or -1/None for none), or a PlanResult."""
    if isinstance(policy, str) and policy == "random":
        return _plan(spec, gamma, theta, sweep, max_sweeps, "random")
    world = world_of(spec)
    table = policy.policy if isinstance(policy, _TableResult) else policy
    rows = list(table)
    if len(rows) != world.rows or any(len(list(row)) != world.cols for row in rows):
        raise ValueError(f"policy: expected {world.rows} rows of {world.cols} actions")
    masks = []
    for r, row in enumerate(rows):
        for c, a in enumerate(row):
            if a is None or (not isinstance(a, str) and int(a) == -1):
                masks.append(0)
            else:
                try:
                    masks.append(1 << action_number(a))
                except ValueError as e:
                    raise ValueError(f"policy[{r}][{c}]: {e}") from None
    return _plan(world, gamma, theta, sweep, max_sweeps, "given", masks)
