# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""A student's argmax with every tie kept: at the start Q is 0 everywhere, so policy() names all four actions in
every state, the walls' directions and the terminals' too."""


class Agent:
    def __init__(self, info):
        self.info = info
        self.table = [[0.0] * 4 for _ in range(info.states)]

    def act(self, state):
        return self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        self.table[state][action] += 0.5 * (reward - self.table[state][action])

    def values(self):
        return [max(row) for row in self.table]

    def policy(self):
        return [[a for a in range(4) if row[a] == max(row)] for row in self.table]
