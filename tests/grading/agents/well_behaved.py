# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""A seeded random walker that passes the isolation assignment's determinism test; the misbehaving agents beside
it are this one with one fault added."""
import random


class Agent:
    def __init__(self, info):
        self.info = info
        self.random = random.Random(info.seed)

    def act(self, state):
        actions = self.info.actions(state)
        return self.random.choice(actions) if actions else None

    def learn(self, state, action, reward, next_state, terminal):
        pass

    def values(self):
        return [0.0] * self.info.states

    def policy(self):
        return [list(self.info.actions(s))[:1] for s in range(self.info.states)]
