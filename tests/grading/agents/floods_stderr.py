# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Writes a gigabyte to stderr: the output limit stops it long before."""
import sys

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def act(self, state):
        chunk = "x" * (1024 * 1024)
        for _ in range(1024):
            sys.stderr.write(chunk)
        return super().act(state)
