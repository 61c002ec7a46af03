# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Raises in learn() after a few steps."""
from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def learn(self, state, action, reward, next_state, terminal):
        raise KeyError("the student's bug")
