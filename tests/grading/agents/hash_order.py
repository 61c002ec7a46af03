# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""The well-behaved walker, but its values come from hash() of a string, which Python salts once per process: two
runs in one process agree, two in two processes do not. The determinism check runs them in two and fails it."""
from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def values(self):
        return [float(hash("salt") % 1000)] * self.info.states
