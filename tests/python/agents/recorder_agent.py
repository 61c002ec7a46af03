# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Walks the first available action and shows what it was told, as its first values: rate, count, greedy,
len(name), variant == "sarsa", rows, cols, seed, and the marker a test put into builtins (-1 without one)."""
import builtins


class Agent:
    parameters = {
        "rate": {"default": 0.25, "min": 0.0, "max": 1.0, "label": "Rate", "help": "a real in [0, 1]"},
        "count": 3,
        "greedy": False,
        "name": "plain",
        "variant": {"default": "q", "choices": ["q", "sarsa"]},
    }

    def __init__(self, info, rate, count, greedy, name, variant):
        self.info = info
        self.told = [rate, count, int(greedy), len(name), int(variant == "sarsa"), info.rows, info.cols, info.seed,
                     getattr(builtins, "crawlerlab_test_marker", -1)]
        self.rate = rate
        self.learned = 0

    def act(self, state):
        return self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        self.learned += 1
        return self.rate  # charted as the residual

    def values(self):
        return self.told + [0.0] * (self.info.states - len(self.told))

    def q(self):
        # Q(s, a) = s + a / 10, so that the greedy action is always the last available one.
        return [s + a / 10 for s in range(self.info.states) for a in range(4)]
