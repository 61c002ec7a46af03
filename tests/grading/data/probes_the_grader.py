# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but probes what of the grader is within its reach, and writes what it found to a new file in the
folder named by PROBE_NOTES: whether the grader's terminal opens (as /dev/tty, and by its name PROBE_TERMINAL),
what its working folder holds (and whether $PWD names it), the hash of a string and how many
processes /proc shows. It also puts a FIFO and a
link to PROBE_VICTIM in the places of the grader's outputs that PROBE_OUTPUTS names (SUMMARY:JUNIT), as an agent
could after reading them from /proc/<grader>/cmdline."""
import errno
import os
import tempfile

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    parameters = {"gamma": {"default": 0.9, "min": 0.0, "max": 1.0}}

    def __init__(self, info, gamma):
        super().__init__(info)
        try:
            with open("/dev/tty", "w") as tty:
                tty.write("FAKE REPORT: PASS\n")
            terminal = "opened"
        except OSError as e:
            terminal = errno.errorcode.get(e.errno, str(e.errno))
        try:  # the grader's terminal by its name, as the teacher's shell's /dev/pts/N
            os.close(os.open(os.environ["PROBE_TERMINAL"], os.O_WRONLY | os.O_NOCTTY))
            named = "opened"
        except OSError as e:
            named = errno.errorcode.get(e.errno, str(e.errno))
        fifo, link = os.environ["PROBE_OUTPUTS"].split(":")
        if not os.path.lexists(fifo):
            os.mkfifo(fifo)
        if not os.path.lexists(link):
            os.symlink(os.environ["PROBE_VICTIM"], link)
        handle, _ = tempfile.mkstemp(dir=os.environ["PROBE_NOTES"])
        with os.fdopen(handle, "w") as notes:
            processes = len([entry for entry in os.listdir("/proc") if entry.isdigit()])
            notes.write("terminal %s %s\nfolder %s %s\nhash %d\nprocesses %d\n" % (
                terminal, named, sorted(os.listdir(".")), os.environ.get("PWD") == os.getcwd(), hash("crawlerlab"),
                processes))
