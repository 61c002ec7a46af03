# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Python agents in a Python process: crawlerlab.learn() loads the python plugin into this interpreter (it must not
start a second one), runs the agent through the runner as the CLI does, and reports a student's mistakes."""
import builtins
import json
import random
import numpy as np
import pytest

import crawlerlab
from conftest import AGENTS, TEMPLATE, cli_json, run_cli


def greedy_path(result, spec):
    """The states and rewards of following the learned greedy policy from the start, at most 50 steps."""
    return greedy_path_of(result.policy, spec)


def greedy_path_of(policy, spec):
    """The states and rewards of following `policy` (a rows x cols array of actions) from the start."""
    env = crawlerlab.make(spec)
    state, _ = env.reset(seed=1)
    path, rewards = [state], []
    for _ in range(50):
        state, reward, terminated, truncated, _ = env.step(int(policy.flat[state]))
        path.append(state)
        rewards.append(reward)
        if terminated:
            break
    return path, rewards


def test_the_template_learns_the_cliffs_optimal_path():
    result = crawlerlab.learn("preset:cliff", TEMPLATE, episodes=500, gamma=1.0, alpha=0.5, epsilon=0.1)
    assert result.episodes == 500
    path, rewards = greedy_path(result, "preset:cliff")
    # Up from the start, along the cliff's edge, down into the goal: 13 steps of -1, the planner's value at γ = 1.
    assert len(rewards) == 13 and sum(rewards) == crawlerlab.solve("preset:cliff", gamma=1).values[3, 0] == -13
    assert all(divmod(s, 12)[0] == 2 for s in path[1:-1])


def test_the_template_learns_the_cliffs_optimal_path_through_the_cli():
    learned = cli_json("learn", "preset:cliff", "--algorithm", TEMPLATE, "--episodes", 500, "--gamma", 1,
                       "--alpha", 0.5, "--epsilon", 0.1)
    assert learned["episodes"] == 500
    names = list(crawlerlab.ACTION_NAMES)
    policy = np.array([[names.index(a) if a else -1 for a in row] for row in learned["policy"]])
    path, rewards = greedy_path_of(policy, "preset:cliff")
    assert len(rewards) == 13 and sum(rewards) == -13, "up, along the cliff's edge, down into the goal"
    assert all(divmod(s, 12)[0] == 2 for s in path[1:-1])


def test_learning_in_python_equals_the_cli_for_a_python_agent_and_a_compiled_one():
    for algorithm, spec, options in [(str(TEMPLATE), "preset:cliff", {"episodes": 50}),
                                     ("valueiteration", "preset:flat", {"steps": 300})]:
        module = crawlerlab.learn(spec, algorithm, seed=4, gamma=0.8, **options)
        flag, count = next(iter(options.items()))
        cli = cli_json("learn", spec, "--algorithm", algorithm, "--seed", 4, "--gamma", 0.8, f"--{flag}", count)
        assert module.json == cli, algorithm


def test_the_agent_uses_this_processs_interpreter_and_gets_its_parameters():
    builtins.crawlerlab_test_marker = 17
    result = crawlerlab.learn("preset:flat", AGENTS / "recorder_agent.py", steps=10, seed=3, rate=0.5, count=7,
                              greedy=True, name="abc", variant="sarsa")
    # rate, count, greedy, len(name), sarsa?, rows, cols, seed, the marker this test put into builtins
    assert result.values.flat[:9].tolist() == [0.5, 7, 1, 3, 1, 5, 5, 3, 17]
    assert result.curves.residual.tolist() == [0.5] * 10
    assert result.q.shape == (5, 5, 4)


def test_an_exception_is_raised_with_the_traceback_and_python_goes_on():
    with pytest.raises(crawlerlab.RunStopped) as stopped:
        crawlerlab.learn("preset:flat", AGENTS / "throwing_agent.py", steps=100)
    text = str(stopped.value)
    assert text.splitlines()[0] == "after step 4: throwing_agent.py, line 20, in update: ZeroDivisionError: division by zero"
    assert "Traceback (most recent call last):" in text
    assert crawlerlab.learn("preset:flat", "qlearning", steps=100).steps == 100


def test_an_exception_in_the_final_snapshot_is_raised_too():
    # q() is first called after the last step, when the runner takes the run's result.
    with pytest.raises(crawlerlab.RunStopped, match=r"^after step 20: late_failing_agent\.py, line 2\d, in q: RuntimeError: q\(\) "
                                                    r"after 20 steps"):
        crawlerlab.learn("preset:flat", AGENTS / "late_failing_agent.py", steps=20, after=20)
    assert crawlerlab.learn("preset:flat", AGENTS / "late_failing_agent.py", steps=19, after=20).q.min() == 1
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", AGENTS / "late_failing_agent.py", "--steps", 20)
    assert code == 1 and "late_failing_agent.py, line 2" in err and "q() after 20 steps" in err


def test_an_endless_loop_is_stopped_at_the_time_limit_and_python_goes_on():
    with pytest.raises(crawlerlab.RunStopped, match=r"did not return within 0\.2 s .*slow_agent\.py, line 1[3-6], in act"):
        crawlerlab.learn("preset:flat", AGENTS / "slow_agent.py", steps=100, time_limit=0.2)
    assert crawlerlab.learn("preset:flat", AGENTS / "recorder_agent.py", steps=5).steps == 5


def test_a_wrong_type_is_reported_and_python_goes_on():
    with pytest.raises(crawlerlab.RunStopped, match=r"Agent\.act\(0\) returned 'up' \(str\)"):
        crawlerlab.learn("preset:flat", AGENTS / "wrong_type_agent.py", steps=10, mistake="act")
    with pytest.raises(ValueError, match="parameter 'mistake': 'typo' is not one of act, learn, values, none"):
        crawlerlab.learn("preset:flat", AGENTS / "wrong_type_agent.py", steps=10, mistake="typo")
    assert crawlerlab.learn("preset:flat", AGENTS / "wrong_type_agent.py", steps=10, mistake="none").steps == 10


def test_the_same_agent_class_runs_in_a_loop_of_ones_own_as_in_the_runner():
    # The Gymnasium-style loop of docs/python.md with the template's Agent: the same seed, the same Q as the runner.
    namespace = {}
    exec(compile(TEMPLATE.read_text(), str(TEMPLATE), "exec"), namespace)
    env = crawlerlab.make("preset:cliff")
    state, info = env.reset(seed=2)
    agent = namespace["Agent"](env.agent_info(seed=2), alpha=0.5, gamma=1.0, epsilon=0.1)
    episodes = 0
    while episodes < 30:
        action = agent.act(state)
        next_state, reward, terminated, truncated, info = env.step(action)
        agent.learn(state, action, reward, next_state, terminated)
        state = next_state
        if terminated or truncated:
            episodes += 1
            state, info = env.reset()
    runner = crawlerlab.learn("preset:cliff", TEMPLATE, episodes=30, seed=2, alpha=0.5, gamma=1.0, epsilon=0.1)
    assert np.array_equal(np.array(agent.q(), dtype=np.float32).reshape(4, 12, 4), runner.q)


def test_the_cli_reports_each_mistake_on_stderr_and_exits_1_for_a_run_and_2_for_a_command_line():
    # A mistake in the agent's code stops the run: a run-time failure, 1.
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", AGENTS / "throwing_agent.py", "--steps", 100)
    assert code == 1 and "throwing_agent.py, line 20, in update: ZeroDivisionError" in err and "Traceback" in err
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", AGENTS / "slow_agent.py", "--set", "time_limit=0.2")
    assert code == 1 and "did not return within 0.2 s" in err and "slow_agent.py, line 1" in err
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", AGENTS / "wrong_type_agent.py")
    assert code == 1 and "wrong_type_agent.py, line 13: Agent.act(0) returned 'up' (str)" in err
    # A file or a parameter that is not there: the command line is wrong, 2.
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", AGENTS / "no_such_agent.py")
    assert code == 2 and "no_such_agent.py: no such file" in err
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", AGENTS / "recorder_agent.py", "--alpha", 0.5)
    assert code == 2 and "--alpha: the algorithm" in err and "has no parameter alpha" in err


def test_a_segmentation_fault_the_agent_sends_its_process_is_reported_with_the_last_call():
    # The signal lands on any thread, outside the marked call: it ended the CLI with 139 and Python's own words.
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", AGENTS / "kills_itself_agent.py", "--steps", 100)
    assert code == 1, err
    # (signal 11, SIGSEGV); in the sanitizer build its report ends in abort(), SIGABRT.
    assert "the process crashed (signal " in err and ") outside a plugin call; the last call was" in err, err


def test_a_policy_that_keeps_every_tie_runs_with_the_unavailable_actions_left_out():
    # The run's check refuses a policy naming an action a state does not have; a Python policy() is masked instead,
    # so that the plain argmax a student writes runs on the cliff (its edges, its terminal).
    result = crawlerlab.learn("preset:cliff", str(AGENTS / "all_ties_agent.py"), steps=200)
    assert result.steps == 200  # it raised RunStopped at the first snapshot: "has up in its policy for state 0 ..."


def test_the_cli_passes_set_and_gamma_to_a_python_agent():
    code, out, err = run_cli("learn", "preset:cliff", "--algorithm", TEMPLATE, "--episodes", 500, "--gamma", 1,
                             "--set", "alpha=0.5,epsilon=0.1", "--json")
    assert code == 0, err
    learned = json.loads(out)
    assert learned["episodes"] == 500
    code, _, err = run_cli("learn", "preset:cliff", "--algorithm", TEMPLATE, "--set", "alpha=2")
    assert code == 2 and "parameter 'alpha': 2 is out of range [0, 1]" in err


def test_the_cli_and_the_module_list_the_python_plugin():
    for listed in (cli_json("plugins")["plugins"], crawlerlab.plugins()):
        python = [p for p in listed if p["id"] == "python"]
        assert len(python) == 1 and python[0]["status"] == "loaded" and python[0]["kind"] == "agent"
