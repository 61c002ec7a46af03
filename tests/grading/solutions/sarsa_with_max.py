# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Broken: SARSA that updates with max_a' Q(s', a'), which is Q-learning: it learns the edge of the cliff."""
import q_learning


class Agent(q_learning.Agent):
    pass
