# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but leaves a child process behind that would sleep for an hour; the child writes its pid to the
file named by FORKED_PID_FILE, so that the test can see that the grader ended it. The agent runs in a PID
namespace of its own, where os.fork() returns the child's pid inside it; /proc (the grader's) names the child by
the pid the test sees."""
import os
import time

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        ready, written = os.pipe()
        if os.fork() == 0:
            with open(os.environ["FORKED_PID_FILE"], "a") as f:
                f.write(os.readlink("/proc/self") + "\n")
            os.close(written)
            time.sleep(3600)
            os._exit(0)
        os.close(written)
        os.read(ready, 1)  # until the child has written its pid
        os.close(ready)
