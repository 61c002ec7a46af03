# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Returns the wrong types; `mistake` chooses where: an action name from act(), a list from learn(), too few values."""


class Agent:
    parameters = {"mistake": {"default": "act", "choices": ["act", "learn", "values", "none"]}}

    def __init__(self, info, mistake):
        self.info = info
        self.mistake = mistake

    def act(self, state):
        return "up" if self.mistake == "act" else self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        return [reward] if self.mistake == "learn" else None

    def values(self):
        return [0.0] * (self.info.states - (1 if self.mistake == "values" else 0))

    def policy(self):
        return [self.info.actions(s)[:1] for s in range(self.info.states)]
