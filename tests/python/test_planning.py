# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""crawlerlab.solve() and evaluate() give exactly what `crawlerlab-cli solve` and `evaluate` print, on every preset."""
import json
import math

import numpy as np
import pytest

import crawlerlab
from conftest import cli_json

PRESETS = crawlerlab.presets()


def test_every_shipped_world_is_a_preset():
    assert sorted(PRESETS) == sorted(["flat", "rough", "sutton-3.5", "sutton-4.1", "cliff", "windy", "aima-4x3",
                                      "frozenlake-4x4", "frozenlake-8x8"])


def same_as_cli(result, cli):
    assert result.json == cli  # every key: values, policy, ties, cycle, sweeps, residual, span, stop
    for r, row in enumerate(cli["values"]):
        for c, v in enumerate(row):
            assert (math.isnan(result.values[r, c]) if v is None else result.values[r, c] == v)
    names = crawlerlab.ACTION_NAMES
    assert [[names[a] if a >= 0 else None for a in row] for row in result.policy.tolist()] == cli["policy"]


@pytest.mark.parametrize("preset", PRESETS)
def test_solve_equals_the_cli_on_every_preset(preset):
    same_as_cli(crawlerlab.solve(f"preset:{preset}", gamma=0.9), cli_json("solve", f"preset:{preset}", "--gamma", 0.9))


@pytest.mark.parametrize("preset", PRESETS)
def test_evaluating_the_random_policy_equals_the_cli_on_every_preset(preset):
    same_as_cli(crawlerlab.evaluate(f"preset:{preset}", gamma=0.9),
                cli_json("evaluate", f"preset:{preset}", "--gamma", 0.9))


def test_options_reach_the_planner_as_the_clis_do():
    same_as_cli(crawlerlab.solve("preset:flat", gamma=0.95, theta=1e-6, sweep="inplace", max_sweeps=50),
                cli_json("solve", "preset:flat", "--gamma", 0.95, "--theta", 1e-6, "--sweep", "inplace",
                         "--max-sweeps", 50))


def test_evaluating_a_given_policy_equals_the_cli_reading_solves_output(tmp_path):
    plan = crawlerlab.solve("preset:sutton-3.5", gamma=0.9)
    policy_file = tmp_path / "policy.json"
    policy_file.write_text(json.dumps(plan.json))
    same_as_cli(crawlerlab.evaluate("preset:sutton-3.5", plan, gamma=0.9),
                cli_json("evaluate", "preset:sutton-3.5", "--policy", policy_file, "--gamma", 0.9))


def test_the_flat_surface_at_095_has_the_papers_ten_step_gait():
    # The paper's Figure 9 world: the 10-step gait of average reward 0.4 (docs/cli.md).
    plan = crawlerlab.solve("crawler:flat", gamma=0.95)
    assert plan.stop == "converged"
    assert plan.cycle["length"] == 10
    assert plan.cycle["average_reward"] == pytest.approx(0.4)
    assert plan.values.shape == (5, 5)


def test_walls_have_no_value():
    plan = crawlerlab.solve("preset:sutton-4.1", gamma=1)
    world = crawlerlab.World.load("preset:sutton-4.1")
    assert np.isnan(plan.values).sum() == sum(line.count("#") for line in world.map)


def test_bad_options_are_refused_with_the_option_named():
    for kwargs, words in [({"gamma": 1.5}, "gamma"), ({"gamma": 0.9, "sweep": "fast"}, "sweep"),
                          ({"gamma": 0.9, "theta": -1}, "theta"), ({"gamma": 0.9, "max_sweeps": 0}, "max_sweeps")]:
        with pytest.raises(ValueError, match=words):
            crawlerlab.solve("preset:flat", **kwargs)
    with pytest.raises(ValueError, match="policy"):
        crawlerlab.evaluate("preset:flat", [[0] * 5] * 4)
