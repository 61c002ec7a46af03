# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Worlds: load, save and edit the grid worlds of docs/world-format.md.

A World holds the world file's canonical JSON, and every edit goes back through CrawlerLab's own world-file
reader, so a world edited here obeys the same rules, with the same messages, as a file.
"""
import json
import os

import numpy as np

from . import _crawlerlab
from ._actions import ACTION_NAMES, action_number


def presets():
    """The names of the shipped worlds, as `preset:NAME` takes them."""
    return list(_crawlerlab.preset_names())


class World:
    """A grid world. Make one with World.load("preset:cliff"), World.load(path), World.from_json(text) or
    World.blank(rows, cols); edit it through its properties and set_* methods; save it with save(path)."""

    def __init__(self, canonical_json):
        self._data = json.loads(canonical_json)

    # --- making and saving ------------------------------------------------------------------------------------

    @classmethod
    def load(cls, path_or_preset):
        """A world file (a path) or a shipped world ("preset:NAME"); ValueError saying what is wrong and where."""
        return cls(_crawlerlab.load_world(os.fspath(path_or_preset)))

    @classmethod
    def from_json(cls, text, source="<string>"):
        """A world from the text of a world file."""
        return cls(_crawlerlab.parse_world(text, source))

    @classmethod
    def blank(cls, rows, cols):
        """A rows x cols world of free cells, every reward 0, the start at (0, 0)."""
        return cls.from_json(json.dumps({"format": "crawlerlab.world", "version": 1, "rows": rows, "cols": cols}))

    def save(self, path):
        """Writes the world file atomically: if writing fails, an existing file stays as it was (OSError)."""
        _crawlerlab.save_world(self.to_json(), os.fspath(path))

    def to_json(self):
        """The world as the text of a world file."""
        return json.dumps(self._data, indent=2)

    def copy(self):
        return World(json.dumps(self._data))

    def _edit(self, change):
        # The edit is tried on a copy and taken only if the world-file reader accepts the result.
        data = json.loads(json.dumps(self._data))
        change(data)
        self._data = json.loads(_crawlerlab.parse_world(json.dumps(data), "<World>"))

    # --- what it is -------------------------------------------------------------------------------------------

    rows = property(lambda self: self._data["rows"])
    cols = property(lambda self: self._data["cols"])
    states = property(lambda self: self.rows * self.cols, doc="rows * cols; state s is row s // cols, col s % cols")

    @property
    def name(self):
        return self._data.get("name", "")

    @name.setter
    def name(self, value):
        self._edit(lambda d: d.__setitem__("name", str(value)))

    @property
    def description(self):
        return self._data.get("description", "")

    @description.setter
    def description(self, value):
        self._edit(lambda d: d.__setitem__("description", str(value)))

    @property
    def map(self):
        """The cells as `rows` strings: . free, # wall, S start, T terminal, C cliff."""
        return list(self._data["map"])

    @map.setter
    def map(self, lines):
        self._edit(lambda d: d.__setitem__("map", [str(line) for line in lines]))

    def cell(self, row, col):
        """The map character of (row, col)."""
        self._check_cell(row, col)
        return self._data["map"][row][col]

    def set_cell(self, row, col, char):
        """Makes (row, col) a cell of kind `char` (. # S T C); "S" moves the start there."""
        self._check_cell(row, col)

        def change(d):
            lines = d["map"]
            if char == "S":
                lines = [line.replace("S", ".") for line in lines]
            line = lines[row]
            lines[row] = line[:col] + str(char) + line[col + 1:]
            d["map"] = lines

        self._edit(change)

    @property
    def start(self):
        """(row, col) of the start cell."""
        for r, line in enumerate(self._data["map"]):
            if "S" in line:
                return (r, line.index("S"))
        return (0, 0)

    @start.setter
    def start(self, cell):
        self.set_cell(cell[0], cell[1], "S")

    @property
    def edges(self):
        """"block": a move off the grid or into a wall is no action; "bounce": it leaves the agent in place."""
        return self._data.get("edges", "block")

    @edges.setter
    def edges(self, rule):
        self._edit(lambda d: d.__setitem__("edges", rule))

    @property
    def slip(self):
        return self._data.get("slip", 0.0)

    @slip.setter
    def slip(self, probability):
        self._edit(lambda d: d.__setitem__("slip", float(probability)))

    @property
    def rewards(self):
        """R(s, a) as a read-only rows x cols x 4 array (set it whole, or use set_reward())."""
        r = self._data.get("rewards", {})
        table = np.zeros((self.rows, self.cols, 4))
        for a, name in enumerate(ACTION_NAMES):
            if name in r:
                table[:, :, a] = np.array(r[name], dtype=float)
        table.flags.writeable = False
        return table

    @rewards.setter
    def rewards(self, table):
        table = np.asarray(table, dtype=float)
        if table.shape != (self.rows, self.cols, 4):
            raise ValueError(f"rewards: expected shape ({self.rows}, {self.cols}, 4), got {table.shape}")
        self._edit(lambda d: d.__setitem__(
            "rewards", {name: table[:, :, a].tolist() for a, name in enumerate(ACTION_NAMES)}))

    def reward(self, row, col, action):
        """R of taking `action` (0..3 or "up", ...) in (row, col)."""
        self._check_cell(row, col)
        return float(self.rewards[row, col, action_number(action)])

    def set_reward(self, row, col, action, value):
        self._check_cell(row, col)
        table = self.rewards.copy()
        table[row, col, action_number(action)] = value
        self.rewards = table

    @property
    def arrive(self):
        """The reward for arriving in each cell (rows x cols, read-only), zeros when the world has none."""
        table = np.array(self._data["arrive"], dtype=float) if "arrive" in self._data else np.zeros((self.rows, self.cols))
        table.flags.writeable = False
        return table

    @arrive.setter
    def arrive(self, table):
        table = np.asarray(table, dtype=float)
        if table.shape != (self.rows, self.cols):
            raise ValueError(f"arrive: expected shape ({self.rows}, {self.cols}), got {table.shape}")
        self._edit(lambda d: d.__setitem__("arrive", table.tolist()))

    @property
    def jumps(self):
        """[{"from": [row, col], "to": [row, col], "reward": r}, ...]"""
        return json.loads(json.dumps(self._data.get("jumps", [])))

    @jumps.setter
    def jumps(self, jumps):
        self._edit(lambda d: d.__setitem__("jumps", list(jumps)))

    @property
    def wind(self):
        """How far a move out of each column is pushed up (cols integers), zeros when there is no wind."""
        return list(self._data.get("wind", [0] * self.cols))

    @wind.setter
    def wind(self, pushes):
        self._edit(lambda d: d.__setitem__("wind", [int(p) for p in pushes]))

    def _check_cell(self, row, col):
        if not (0 <= row < self.rows and 0 <= col < self.cols):
            raise IndexError(f"cell ({row}, {col}) is outside the {self.rows} x {self.cols} world")

    def __eq__(self, other):
        return isinstance(other, World) and self._data == other._data

    def __repr__(self):
        return f"<World {self.name or 'unnamed'!r} {self.rows}x{self.cols}>"
