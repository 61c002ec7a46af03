# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Learns nothing, and its q() raises once it has learned `after` steps: after a run's last step, if it has that many."""


class Agent:
    parameters = {"after": {"default": 20, "min": 1, "max": 1000}}

    def __init__(self, info, after):
        self.info = info
        self.after = after
        self.learned = 0

    def act(self, state):
        return self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        self.learned += 1

    def q(self):
        if self.learned >= self.after:
            raise RuntimeError(f"q() after {self.learned} steps")
        return [1.0] * (self.info.states * 4)
