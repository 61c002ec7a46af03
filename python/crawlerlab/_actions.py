# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Actions as CrawlerLab numbers them (0 up, 1 down, 2 left, 3 right) and as bit masks of a state's actions."""

ACTION_NAMES = ("up", "down", "left", "right")
UP, DOWN, LEFT, RIGHT = range(4)


def action_number(action):
    """An action given as a number 0..3 or a name ("up", ...) as its number; ValueError for anything else."""
    if isinstance(action, str):
        if action in ACTION_NAMES:
            return ACTION_NAMES.index(action)
        raise ValueError(f"unknown action {action!r} (expected one of {', '.join(ACTION_NAMES)})")
    if isinstance(action, bool) or not hasattr(action, "__index__"):
        raise ValueError(f"an action is 0..3 or a name, not {action!r}")
    number = action.__index__()
    if not 0 <= number < 4:
        raise ValueError(f"an action is 0 (up), 1 (down), 2 (left) or 3 (right), not {number}")
    return number


def actions_of_mask(mask):
    """The list of actions whose bit is set in `mask`."""
    return [a for a in range(4) if mask >> a & 1]
