# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""An agent's file and the files beside it: their names cannot stand in for the plugin's own modules. Through the
CLI, whose interpreter has imported nothing yet (this process has the standard library's random already)."""
import shutil

from conftest import AGENTS, TEMPLATE, run_cli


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
    assert code == 2 and err.startswith("crawlerlab-cli learn: the run stopped: agent.py, line 20, in update: "
                                        "ZeroDivisionError: division by zero\nTraceback"), err
