# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Reference solution of assignments/sarsa_cliff: SARSA, on-policy: the target is the action the agent takes next,
chosen ε-greedily before the update, so on the cliff it learns the path that stays clear of the edge."""
import q_learning


class Agent(q_learning.Agent):
    def __init__(self, info, alpha, gamma, epsilon):
        super().__init__(info, alpha, gamma, epsilon)
        self.next_action = None

    def act(self, state):
        if self.next_action is not None:
            action, self.next_action = self.next_action, None
            return action
        return super().act(state)

    def target(self, next_state, terminal):
        if terminal or not self.info.actions(next_state):
            return 0.0
        self.next_action = super().act(next_state)
        return self.table[next_state][self.next_action]

    def end_episode(self):
        self.next_action = None  # the next episode starts at the start cell, not where this one ended
