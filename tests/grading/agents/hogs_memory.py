# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Keeps every list it makes: the memory limit stops it."""
from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def act(self, state):
        hoard = []
        while True:
            hoard.append(bytearray(16 * 1024 * 1024))
