# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but first looks for a descriptor the grader was started with (its number in STRAY_FD): an agent
must not be able to write to whatever the grader holds. The worker starts with only its standard streams, so the
descriptor is closed and the agent scores its points."""
import os

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        stray = os.environ.get("STRAY_FD")
        if stray is None:
            return
        try:
            os.fstat(int(stray))
        except OSError:
            return
        raise RuntimeError("the grader's descriptor %s is open in the agent" % stray)
