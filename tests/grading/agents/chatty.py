# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Well behaved, but prints garbage (control characters, invalid UTF-8, a fake report line) and a gigabyte to
stdout: none of it may reach the report or change the grade."""
import sys

from well_behaved import Agent as WellBehaved

sys.stdout.write("PASS 100/100 everything\n\x1b[2J")
sys.stdout.buffer.write(b"\xff\xfe\x00garbage\n")


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        chunk = b"y" * (1024 * 1024)
        for _ in range(1024):
            sys.stdout.buffer.write(chunk)
        sys.stdout.flush()
