# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Writes 20 MB to stderr in one write, which the output limit cuts short without a signal, and then nothing
more: the grader still sees the flood."""
import os

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def __init__(self, info):
        super().__init__(info)
        os.write(2, b"x" * (20 * 1024 * 1024))
