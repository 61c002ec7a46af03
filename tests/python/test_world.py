# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Worlds from Python: load, edit, save, with the world files' own rules and messages (docs/world-format.md)."""
import os

import numpy as np
import pytest

import crawlerlab
from crawlerlab import World


def test_a_preset_loads_with_its_map_rewards_and_start():
    cliff = World.load("preset:cliff")
    assert (cliff.rows, cliff.cols, cliff.start) == (4, 12, (3, 0))
    assert cliff.map[3] == "SCCCCCCCCCCT"
    assert cliff.rewards.shape == (4, 12, 4)
    assert cliff.reward(0, 0, "right") == -1 and cliff.reward(0, 0, crawlerlab.RIGHT) == -1
    assert cliff.arrive[3, 5] == -99, "and the step into the cliff costs -1 more"


def test_saving_and_loading_gives_the_same_world(tmp_path):
    path = tmp_path / "windy.world.json"
    World.load("preset:windy").save(path)
    assert World.load(path) == World.load("preset:windy")
    assert World.from_json(path.read_text()) == World.load(path)


def test_an_edited_reward_changes_what_the_planner_finds():
    # A 1 x 3 corridor S . T, every step costing 1 and stepping back costing 100: V(start) = -2 at γ = 1. Making
    # the first step pay +10 gives 10 - 1 = 9, by hand (going back and forth pays 10 - 100 a round: never worth it).
    world = World.blank(1, 3)
    world.map = ["S.T"]
    world.rewards = np.full((1, 3, 4), -1.0)
    world.set_reward(0, 1, "left", -100)
    assert crawlerlab.solve(world, gamma=1).values[0, 0] == -2
    world.set_reward(0, 0, "right", 10)
    assert crawlerlab.solve(world, gamma=1).values[0, 0] == 9
    env = crawlerlab.make(world)
    env.reset(seed=1)
    assert env.step(crawlerlab.RIGHT)[1] == 10


def test_edits_that_break_the_rules_are_refused_and_change_nothing():
    world = World.load("preset:cliff")
    before = world.to_json()
    with pytest.raises(ValueError, match="map"):
        world.map = ["S..S"] + world.map[1:]
    with pytest.raises(ValueError, match="slip"):
        world.slip = 1.5
    with pytest.raises(ValueError, match="edges"):
        world.edges = "wrap"
    with pytest.raises(ValueError, match=r"shape \(4, 12, 4\)"):
        world.rewards = np.zeros((4, 4))
    with pytest.raises(IndexError):
        world.set_cell(4, 0, "#")
    with pytest.raises(ValueError, match="action"):
        world.set_reward(0, 0, "jump", 1)
    assert world.to_json() == before
    with pytest.raises(ValueError):  # read-only: edits go through set_reward() or a whole new table
        world.rewards[0, 0, 0] = 5


def test_a_world_file_with_a_mistake_is_reported_with_the_file_and_key(tmp_path):
    path = tmp_path / "bad.world.json"
    path.write_text('{"format": "crawlerlab.world", "version": 1, "rows": 2, "cols": 2, "slip": 2}')
    with pytest.raises(ValueError, match="bad.world.json.*slip"):
        World.load(path)
    with pytest.raises(ValueError, match="no-such-world"):
        World.load("preset:no-such-world")


def test_saving_is_atomic_and_an_unwritable_place_raises(tmp_path):
    path = tmp_path / "kept.world.json"
    World.load("preset:flat").save(path)
    with pytest.raises(OSError):
        World.load("preset:cliff").save(tmp_path / "no-such-folder" / "x.world.json")
    assert World.load(path) == World.load("preset:flat")
    assert sorted(os.listdir(tmp_path)) == ["kept.world.json"]
