# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Reference solution of assignments/q_learning and assignments/exploration: tabular Q-learning, ε-greedy, ties
broken at random with the run's seed."""
import random


class Agent:
    parameters = {
        "alpha": {"default": 0.5, "min": 0.0, "max": 1.0},
        "gamma": {"default": 0.9, "min": 0.0, "max": 1.0},
        "epsilon": {"default": 0.1, "min": 0.0, "max": 1.0},
    }
    explores = True  # the broken solution beside this one sets it False

    def __init__(self, info, alpha, gamma, epsilon):
        self.info, self.alpha, self.gamma, self.epsilon = info, alpha, gamma, epsilon
        self.random = random.Random(info.seed)
        self.table = [[0.0] * 4 for _ in range(info.states)]

    def greedy(self, state):
        actions = self.info.actions(state)
        best = max(self.table[state][a] for a in actions)
        return [a for a in actions if self.table[state][a] == best]

    def act(self, state):
        actions = self.info.actions(state)
        if not actions:
            return None
        if self.explores and self.random.random() < self.epsilon:
            return self.random.choice(actions)
        return self.random.choice(self.greedy(state))

    def target(self, next_state, terminal):
        if terminal or not self.info.actions(next_state):
            return 0.0
        return max(self.table[next_state][a] for a in self.info.actions(next_state))

    def learn(self, state, action, reward, next_state, terminal):
        error = reward + self.gamma * self.target(next_state, terminal) - self.table[state][action]
        self.table[state][action] += self.alpha * error
        return error

    def q(self):
        return [value for row in self.table for value in row]
