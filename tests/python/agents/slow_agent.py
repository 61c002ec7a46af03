# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Never returns from its 3rd act(), and swallows ordinary exceptions while it loops: the time limit must stop it."""


class Agent:
    def __init__(self, info):
        self.info = info
        self.acted = 0

    def act(self, state):
        self.acted += 1
        while self.acted >= 3:
            try:
                pass  # the endless loop
            except Exception:
                pass
        return self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        pass

    def q(self):
        return [0.0] * (self.info.states * 4)
