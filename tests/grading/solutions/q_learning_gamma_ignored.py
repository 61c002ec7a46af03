# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Broken: the reference Q-learning, but with the discount written into the code (0.9, the usual one) instead of
the parameter gamma it is given, so it prefers a near reward to a larger one that the given gamma makes worth
the way."""
import q_learning


class Agent(q_learning.Agent):
    def __init__(self, info, alpha, gamma, epsilon):
        super().__init__(info, alpha, 0.9, epsilon)
