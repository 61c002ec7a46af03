# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""The serial-crawler plugin from Python: the virtual robot (crawlerlab-vcrawler) as a Gymnasium-style environment,
and a Python agent driving it through the runner in remote mode (docs/robot.md, docs/python.md)."""
from numbers import Real

import numpy as np
import pytest

import crawlerlab
from conftest import TEMPLATE


def test_the_robot_follows_the_env_contract(virtual_crawler):
    env = crawlerlab.make("serial-crawler", port=virtual_crawler)
    assert (env.rows, env.cols) == (5, 5) and env.world is None, "the grid comes from Hello; a robot has no model"
    assert env.max_episode_steps is None
    observation, info = env.reset(seed=1)
    assert observation in env.observation_space and isinstance(info, dict)
    moved = 0.0
    # The virtual crawler walks the robot's kinematic crawler at its grid (core::robotCrawler): its tip reaches the
    # carpet in the upper rows only, so a short random walk from the middle cell may count nothing at all.
    for _ in range(80):
        observation, reward, terminated, truncated, info = env.step(env.action_space.sample(info["action_mask"]))
        assert observation in env.observation_space and isinstance(reward, Real)
        assert (terminated, truncated) == (False, False), "the crawler's task never ends"
        moved += abs(reward)
    assert moved > 0, "the encoder counted the moves"
    env.close()


def test_a_python_agent_learns_on_the_robot_in_remote_mode(virtual_crawler):
    result = crawlerlab.learn("serial-crawler", TEMPLATE, environment={"port": virtual_crawler}, steps=1500,
                              gamma=0.9, alpha=0.5, epsilon=0.2)
    assert result.steps == 1500 and result.cycle is None
    rewards = result.curves.reward
    # Q-learning on the robot (docs/robot.md): the last 300 steps gain more per step than the first 300. After
    # 600 steps (200 against 200) it sometimes had not learned yet; after 1500, seeds 1-4 gave 2.9-5.3 per step
    # at the end against 0.1-1.6 at the start.
    assert np.mean(rewards[-300:]) > np.mean(rewards[:300])


def test_a_port_without_a_robot_is_named_in_the_error():
    with pytest.raises(ValueError, match="/nonexistent/tty"):
        crawlerlab.make("serial-crawler", port="/nonexistent/tty")
