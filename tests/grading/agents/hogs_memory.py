# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Asks for a gigabyte at a time and keeps it: the memory limit stops it at the first."""
from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def act(self, state):
        hoard = []
        while True:
            hoard.append(bytearray(1024 * 1024 * 1024))
