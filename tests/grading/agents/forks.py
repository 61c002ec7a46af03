# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but forks a child that would hold memory of its own beside the agent's, each under its own memory
limit, and sleep for an hour. The agent runs as one process, whose threads share the one limit: the fork fails."""
import os
import time

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        if os.fork() == 0:
            hoard = bytearray(100 * 1024 * 1024)
            time.sleep(3600)
            os._exit(len(hoard) & 0)
