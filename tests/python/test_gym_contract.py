# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Every environment plugin against Gymnasium's documented Env contract (gymnasium.Env, gymnasium.spaces.Discrete,
"Make and register"):

- reset(*, seed=None, options=None) -> (observation, info): the observation is an element of observation_space, info
  a dict; a seed resets the PRNG (np_random) even if it exists; seed=None on an environment that has one does not.
- step(action) -> (observation, reward, terminated, truncated, info): reward a SupportsFloat, terminated whether a
  terminal state of the MDP was reached, truncated whether a condition outside the MDP (a time limit) ended it; after
  either, reset() must be called.
- action_space and observation_space: Discrete with n and start; sample() is an element, sample(mask) with an int8
  mask of shape (n,) draws only where the mask is 1 (start when it is all 0); contains(); seed() makes sampling
  reproducible.
- render() follows render_mode fixed at construction: None gives nothing, "rgb_array" an np.ndarray of shape (x, y, 3),
  "ansi" a str; metadata["render_modes"] lists them. close() may be called again without an error.
"""
from numbers import Real

import numpy as np
import pytest

import crawlerlab
from conftest import SOURCE_DIR

# Every environment plugin, in the CLI's spellings: the grid world (a preset, a file, a slippery world), the
# reward-table crawler, the kinematic crawler on each surface.
SPECS = ["preset:cliff", "preset:frozenlake-4x4", str(SOURCE_DIR / "worlds" / "windy.world.json"), "crawler",
         "crawler:rough", "crawler:carpet", "crawler:table", "crawler:snow", "crawler:cs188"]


def check_observation(env, observation):
    assert isinstance(observation, int)
    assert observation in env.observation_space
    assert env.observation_space.contains(observation)


def check_info(env, info, observation):
    assert isinstance(info, dict)
    mask = info["action_mask"]
    assert isinstance(mask, np.ndarray) and mask.dtype == np.int8 and mask.shape == (4,)
    assert mask.tolist() == [int(a in env.available_actions(observation)) for a in range(4)]


def rollout(env, seed, steps=60):
    """(observations, rewards, terminated, truncated) of `steps` steps from reset(seed), with actions drawn by the
    action space seeded the same way, resetting after every end."""
    observation, info = env.reset(seed=seed)
    env.action_space.seed(seed)
    trace = []
    for _ in range(steps):
        action = env.action_space.sample(info["action_mask"])
        observation, reward, terminated, truncated, info = env.step(action)
        trace.append((observation, reward, terminated, truncated))
        if terminated or truncated:
            observation, info = env.reset()
    return trace


@pytest.mark.parametrize("spec", SPECS)
def test_reset_and_step_return_what_the_contract_says(spec):
    env = crawlerlab.make(spec)
    assert env.observation_space.n == env.rows * env.cols and env.observation_space.start == 0
    assert env.action_space.n == 4 and env.action_space.start == 0
    result = env.reset(seed=5)
    assert isinstance(result, tuple) and len(result) == 2
    observation, info = result
    check_observation(env, observation)
    check_info(env, info, observation)
    assert isinstance(env.np_random, np.random.Generator)
    for _ in range(30):
        result = env.step(env.action_space.sample(info["action_mask"]))
        assert isinstance(result, tuple) and len(result) == 5
        observation, reward, terminated, truncated, info = result
        check_observation(env, observation)
        assert isinstance(reward, Real) and np.isfinite(reward)
        assert type(terminated) is bool and type(truncated) is bool
        check_info(env, info, observation)
        if terminated or truncated:
            observation, info = env.reset()
    env.close()
    env.close()  # a second close has no effect


@pytest.mark.parametrize("spec", ["preset:frozenlake-4x4", "crawler:carpet"])
def test_the_same_seed_gives_the_same_episodes_and_other_seeds_other_ones(spec):
    first, again = rollout(crawlerlab.make(spec), 11), rollout(crawlerlab.make(spec), 11)
    assert first == again
    others = {tuple(rollout(crawlerlab.make(spec), seed)) for seed in (12, 13, 14)}
    assert any(trace != tuple(first) for trace in others)


def rollout_without_seed(env, steps=40):
    """Like rollout(), but the environment is reset without a seed: its PRNG goes on from where it is."""
    env.action_space.seed(3)
    observation, info = env.reset()
    trace = []
    for _ in range(steps):
        observation, reward, terminated, truncated, info = env.step(env.action_space.sample(info["action_mask"]))
        trace.append((observation, reward, terminated, truncated))
        if terminated or truncated:
            observation, info = env.reset()
    return trace


def test_reset_without_a_seed_continues_the_stream_and_a_seed_restarts_it():
    # FrozenLake slips, so what happens depends on the environment's random stream.
    fresh = crawlerlab.make("preset:frozenlake-4x4")
    fresh.reset(seed=7)
    from_the_seed = rollout_without_seed(fresh)
    used = crawlerlab.make("preset:frozenlake-4x4")
    first = rollout(used, 7)
    assert rollout_without_seed(used) != from_the_seed, "reset(seed=None) must not reseed"
    assert used.np_random_seed == 7, "nor change the seed"
    assert rollout(used, 7) == first, "reset(seed=7) starts the stream again"


def test_a_first_reset_without_a_seed_seeds_from_entropy():
    env = crawlerlab.make("preset:frozenlake-4x4")
    env.reset()
    assert isinstance(env.np_random, np.random.Generator)
    assert isinstance(env.np_random_seed, int)


def test_reaching_a_terminal_cell_terminates_and_the_step_limit_truncates():
    # Cliff walking: up from the start, eleven times right, down into the goal (Sutton & Barto, Example 6.6).
    env = crawlerlab.make("preset:cliff", max_episode_steps=20)
    observation, _ = env.reset(seed=1)
    path = [crawlerlab.UP] + [crawlerlab.RIGHT] * 11 + [crawlerlab.DOWN]
    for i, action in enumerate(path):
        observation, reward, terminated, truncated, _ = env.step(action)
        assert reward == -1
        assert terminated == (i == len(path) - 1) and not truncated
    assert divmod(observation, env.cols) == (3, 11)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(crawlerlab.UP)
    # Twenty steps back and forth never reach the goal: the twentieth is truncated, not terminated.
    env.reset()
    for i in range(20):
        _, _, terminated, truncated, _ = env.step(crawlerlab.UP if i % 2 == 0 else crawlerlab.DOWN)
        assert not terminated and truncated == (i == 19)
    assert crawlerlab.make("preset:cliff").max_episode_steps == 10000, "the CLI's episode limit"
    assert crawlerlab.make("crawler:flat").max_episode_steps is None, "the crawler's task never ends"


def test_a_dead_end_terminates_the_episode():
    # A jump from the start into (0, 2), which walls and the grid's edges leave without a move: a dead end.
    world = crawlerlab.World.from_json('{"format": "crawlerlab.world", "version": 1, "rows": 2, "cols": 3, '
                                       '"map": ["S#.", "###"], "jumps": [{"from": [0, 0], "to": [0, 2], "reward": 5}]}')
    env = crawlerlab.make(world)
    env.reset(seed=1)
    observation, reward, terminated, truncated, info = env.step(crawlerlab.RIGHT)
    assert (observation, reward, terminated, truncated) == (2, 5.0, True, False)
    assert info["dead_end"] and info["action_mask"].tolist() == [0, 0, 0, 0]


def test_the_discrete_spaces_behave_as_documented():
    env = crawlerlab.make("preset:cliff")
    space = env.action_space
    assert repr(space) == "Discrete(4)" and space.shape == () and space.dtype == np.int64
    for x in (0, 3, np.int64(2), np.int32(1), np.array(1)):
        assert space.contains(x)
    for x in (4, -1, 1.0, "1", None, True, [1], np.array([1])):
        assert not space.contains(x)
    space.seed(42)
    first = [space.sample() for _ in range(20)]
    space.seed(42)
    assert [space.sample() for _ in range(20)] == first
    assert all(isinstance(a, np.integer) and a in space for a in first)
    assert len(set(int(a) for a in first)) > 1
    only_left = np.array([0, 0, 1, 0], dtype=np.int8)
    assert {int(space.sample(only_left)) for _ in range(20)} == {2}
    assert space.sample(np.zeros(4, dtype=np.int8)) == space.start, "no allowed action: start"
    with pytest.raises(ValueError):
        space.sample(np.array([1, 1, 1], dtype=np.int8))


def test_an_unavailable_action_or_a_value_outside_the_space_is_refused():
    env = crawlerlab.make("preset:flat")
    observation, info = env.reset(seed=1)
    blocked = int(np.flatnonzero(info["action_mask"] == 0)[0])
    with pytest.raises(ValueError, match=f"action {blocked} is not available in state {observation}"):
        env.step(blocked)
    for action in (4, -1, 1.5, "up"):
        with pytest.raises(ValueError, match="an action is an int"):
            env.step(action)
    with pytest.raises(RuntimeError, match="reset"):
        crawlerlab.make("preset:flat").step(0)
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"start": 3})


@pytest.mark.parametrize("spec,shape", [("preset:cliff", (4 * 32, 12 * 32, 3)), ("crawler:carpet", (320, 480, 3))])
def test_render_follows_the_render_mode(spec, shape):
    assert crawlerlab.make(spec).render() is None
    env = crawlerlab.make(spec, render_mode="rgb_array")
    assert env.metadata["render_modes"] == ["rgb_array", "ansi"]
    env.reset(seed=1)
    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8 and frame.shape == shape
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 3, "a picture, not a blank"
    text = crawlerlab.make(spec, render_mode="ansi")
    text.reset(seed=1)
    assert isinstance(text.render(), str) and "@" in text.render()
    with pytest.raises(ValueError, match="render_mode"):
        crawlerlab.make(spec, render_mode="human")


def test_the_crawlers_picture_shows_its_arm_where_the_move_took_it():
    env = crawlerlab.make("crawler:carpet", render_mode="rgb_array")
    env.reset(seed=1)
    before = env.render()
    env.step(env.available_actions(env.reset(seed=1)[0])[0])
    assert not np.array_equal(env.render(), before)


def test_the_value_table_shades_the_grid():
    env = crawlerlab.make("preset:cliff", render_mode="rgb_array")
    env.reset(seed=1)
    plain = env.render()
    env.values = crawlerlab.solve("preset:cliff", gamma=0.9).values
    shaded = env.render()
    assert not np.array_equal(plain, shaded)
