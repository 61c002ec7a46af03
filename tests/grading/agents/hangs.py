# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Never returns from act()."""
from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def act(self, state):
        while True:
            pass
