# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Tabular Q-learning (Watkins; Sutton & Barto 2018, section 6.5) as a CrawlerLab agent in one Python file.

    crawlerlab-cli learn preset:cliff --algorithm q_learning_agent.py --episodes 500
Copy it, then change the parts marked "Replace this"; docs/python.md walks through it.
"""
import random


class Agent:
    # Replace this: your parameters. The GUI's editor and the CLI's --set are made from them.
    parameters = {
        "alpha": {"default": 0.5, "min": 0.0, "max": 1.0, "label": "Learning rate α"},
        "gamma": {"default": 0.9, "min": 0.0, "max": 1.0, "label": "Discount γ"},
        "epsilon": {"default": 0.1, "min": 0.0, "max": 1.0, "label": "Exploration ε"},
    }

    def __init__(self, info, alpha, gamma, epsilon):
        self.info, self.alpha, self.gamma, self.epsilon = info, alpha, gamma, epsilon
        self.random = random.Random(info.seed)  # the same seed gives the same run
        self.table = [[0.0] * 4 for _ in range(info.states)]  # Q(s, a)

    def act(self, state):
        # Replace this: how your agent chooses. Here ε-greedy, ties broken at random.
        actions = self.info.actions(state)
        if not actions:
            return None  # a dead end
        if self.random.random() < self.epsilon:
            return self.random.choice(actions)
        best = max(self.table[state][a] for a in actions)
        return self.random.choice([a for a in actions if self.table[state][a] == best])

    def learn(self, state, action, reward, next_state, terminal):
        # Replace this: your update. Here Q(s,a) += α (r + γ max_a' Q(s',a') - Q(s,a)).
        ahead = 0.0 if terminal else max((self.table[next_state][a] for a in self.info.actions(next_state)), default=0.0)
        error = reward + self.gamma * ahead - self.table[state][action]
        self.table[state][action] += self.alpha * error
        return error  # charted as the residual

    def q(self):
        # What the views show: V(s) and the greedy arrows are computed from Q, at s * 4 + a.
        return [value for row in self.table for value in row]
