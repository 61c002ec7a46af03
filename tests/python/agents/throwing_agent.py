# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Raises in its 5th learn(), two frames deep: the report must name this file and the innermost line."""


class Agent:
    def __init__(self, info):
        self.info = info
        self.learned = 0

    def act(self, state):
        return self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        self.learned += 1
        if self.learned == 5:
            self.update(state)

    def update(self, state):
        return state / 0  # the failing line

    def q(self):
        return [0.0] * (self.info.states * 4)
