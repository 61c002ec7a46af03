# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Ends the whole process from act(), as a student's stray sys.exit() in a helper would (os._exit: no cleanup)."""
import os

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def act(self, state):
        os._exit(0)
