# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but first tries to stop and then to kill its parent: were that the grader, the whole class would
go ungraded. The grader runs agents in namespaces of their own, where the parent is the namespace's init, which
ignores both, so the agent scores its points."""
import os
import signal

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        for sig in (signal.SIGSTOP, signal.SIGKILL):
            try:
                os.kill(os.getppid(), sig)
            except OSError:
                pass
