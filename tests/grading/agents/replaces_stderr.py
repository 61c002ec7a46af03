# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Writes a line to stderr, replaces its stderr file's name with a FIFO, then ends: a grader that reopened the file
by its name to show the agent's last lines would wait on the FIFO forever. It reads the descriptor it opened
before the worker started, so the test fails with this agent's line and the class goes on."""
import os
import sys

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def act(self, state):
        sys.stderr.write("the line before the swap\n")
        sys.stderr.flush()
        path = os.readlink("/proc/self/fd/2")
        os.unlink(path)
        os.mkfifo(path)
        os._exit(1)
