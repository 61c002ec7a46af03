# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""An agent that sends its own process a segmentation fault in its fifth act(): the signal is the process's, so
another thread than the one in the call may take it."""
import os


class Agent:
    def __init__(self, info):
        self.info = info
        self.acts = 0

    def act(self, state):
        self.acts += 1
        if self.acts == 5:
            os.kill(os.getpid(), 11)
        return self.info.actions(state)[0]

    def learn(self, state, action, reward, next_state, terminal):
        pass

    def q(self):
        return [0.0] * (self.info.states * 4)
