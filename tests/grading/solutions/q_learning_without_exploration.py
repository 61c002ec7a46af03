# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Broken: the reference Q-learning, but it never explores (ε is read and ignored), so it keeps the first gait
that pays."""
import q_learning


class Agent(q_learning.Agent):
    explores = False
