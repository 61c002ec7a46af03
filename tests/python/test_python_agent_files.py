# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""An agent's file and the files beside it: their names cannot stand in for the plugin's own modules (through the
CLI, whose interpreter has imported nothing yet; this process has the standard library's random already), and its
helper modules are read again at every load, from its own folder."""
import resource
import shutil
import subprocess

import crawlerlab

from conftest import AGENTS, CLI, TEMPLATE, run_cli


def test_an_agent_named_random_py_learns(tmp_path):
    agent = tmp_path / "random.py"  # the template's own `import random` finds the standard library's
    shutil.copy(TEMPLATE, agent)
    code, out, err = run_cli("learn", "preset:cliff", "--algorithm", agent, "--steps", 100, "--json")
    assert code == 0, err


def test_a_random_py_and_a_traceback_py_beside_the_agent_change_nothing(tmp_path):
    shutil.copy(AGENTS / "throwing_agent.py", tmp_path / "agent.py")
    for name in ("random.py", "traceback.py"):
        (tmp_path / name).write_text("students_module = True\n")
    code, _, err = run_cli("learn", "preset:flat", "--algorithm", tmp_path / "agent.py", "--steps", 100)
    assert code == 1 and err.startswith("crawlerlab-cli learn: the run stopped: after step 4: agent.py, line 20, in update: "
                                        "ZeroDivisionError: division by zero\nTraceback"), err


HELPER_AGENT = """
import helper


class Agent:
    def __init__(self, info):
        self.info = info

    def act(self, state):
        return self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        pass

    def q(self):
        return [helper.VALUE] * (self.info.states * 4)
"""


def test_each_load_reads_the_helpers_beside_the_agent_again(tmp_path):
    def learned(folder):
        return set(crawlerlab.learn("preset:flat", tmp_path / folder / "agent.py", steps=5).q.flat)

    for folder in ("first", "second"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "agent.py").write_text(HELPER_AGENT)
    (tmp_path / "first" / "helper.py").write_text("VALUE = 1\n")
    (tmp_path / "second" / "helper").mkdir()  # a package this time
    (tmp_path / "second" / "helper" / "__init__.py").write_text("VALUE = 3\n")
    assert learned("first") == {1}
    (tmp_path / "first" / "helper.py").write_text("VALUE = 22\n")  # as an edit before Reload
    assert learned("first") == {22}
    assert learned("second") == {3}, "the second folder's own helper, not the first one's"
    assert learned("first") == {22}


CRASHING_AGENT = """import ctypes


class Agent:
    def __init__(self, info):
        self.info = info

    def act(self, state):
        return ctypes.string_at(0)  # reads address 0

    def learn(self, state, action, reward, next_state, terminal):
        pass

    def q(self):
        return [0.0] * (self.info.states * 4)
"""


def test_a_crash_in_the_agents_code_names_its_file_and_line(tmp_path):
    agent = tmp_path / "crashing_agent.py"
    agent.write_text(CRASHING_AGENT)
    limit_core = lambda: resource.setrlimit(resource.RLIMIT_CORE, (0, 0))  # noqa: E731 (no core file)
    result = subprocess.run([str(CLI), "learn", "preset:flat", "--algorithm", str(agent), "--steps", "5"],
                            capture_output=True, text=True, timeout=60, preexec_fn=limit_core)
    # The traceback from Python's fault handler, then the CLI's watching process names the call (exit code 1).
    assert result.returncode == 1, result.stderr
    assert "Fatal Python error: Segmentation fault" in result.stderr
    assert "the agent python crashed in act() (signal 11, SIGSEGV)" in result.stderr, result.stderr
    assert f'File "{agent}", line 9 in act' in result.stderr, result.stderr
