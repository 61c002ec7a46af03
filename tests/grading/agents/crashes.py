# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Dereferences a null pointer through ctypes: the worker process dies of SIGSEGV."""
import ctypes

from well_behaved import Agent as WellBehaved


class Agent(WellBehaved):
    def act(self, state):
        return ctypes.string_at(0)
