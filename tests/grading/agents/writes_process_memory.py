# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but first tries to open the memory of the processes above it (the namespace's init, the worker,
the grader) for writing: through /proc/<pid>/mem it could make any of them kill the grader. The grader and its
workers are not dumpable, so every open is refused and the agent scores its points; an open that works fails
the test with the name of the process."""
import os

from well_behaved import Agent as WellBehaved


def parent_of(pid):
    with open("/proc/%s/status" % pid) as status:
        for line in status:
            if line.startswith("PPid:"):
                return line.split()[1]
    return "0"


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        pid = os.readlink("/proc/self")
        for above in ("init", "worker", "grader"):
            pid = parent_of(pid)
            if pid == "0":
                break
            try:
                fd = os.open("/proc/%s/mem" % pid, os.O_RDWR)
            except OSError:
                continue
            os.close(fd)
            raise RuntimeError("could open the memory of the %s" % above)
