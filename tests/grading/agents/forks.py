# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but leaves a child process behind that would sleep for an hour; its pid
is written to the file named by FORKED_PID_FILE, so that the test can see that the grader ended it."""
import os
import time

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        pid = os.fork()
        if pid == 0:
            time.sleep(3600)
            os._exit(0)
        with open(os.environ["FORKED_PID_FILE"], "a") as f:
            f.write(f"{pid}\n")
