# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""A grid world as an RGB array for render(): the cells, the values when there are some, and where the agent is."""
import numpy as np

CELL = 32  # pixels a side
_COLOURS = {
    ".": (236, 236, 236),  # free
    "S": (200, 222, 255),  # start
    "#": (70, 70, 70),     # wall
    "T": (255, 214, 102),  # terminal
    "C": (170, 40, 40),    # cliff
}
AGENT = (30, 90, 200)


def _value_colour(value, largest):
    # Green for positive values, red for negative ones, white for 0, as the workbench's value table shows them.
    if not np.isfinite(value) or largest == 0:
        return (236, 236, 236)
    t = min(1.0, abs(value) / largest)
    fade = int(round(236 * (1 - t) + 60 * t))
    return (fade, 200, fade) if value > 0 else (230, fade, fade)


def grid_image(map_lines, state, values=None):
    """rows*CELL x cols*CELL x 3 uint8: each cell in its kind's colour (or shaded by `values`, rows x cols, where
    it is free), a grid line between cells, and the agent's state as a disc."""
    rows, cols = len(map_lines), len(map_lines[0])
    image = np.zeros((rows * CELL, cols * CELL, 3), dtype=np.uint8)
    largest = 0.0
    if values is not None:
        values = np.asarray(values, dtype=float).reshape(rows, cols)
        finite = values[np.isfinite(values)]
        largest = float(np.max(np.abs(finite))) if finite.size else 0.0
    for r in range(rows):
        for c in range(cols):
            kind = map_lines[r][c]
            colour = _COLOURS.get(kind, _COLOURS["."])
            if values is not None and kind in ".S":
                colour = _value_colour(values[r, c], largest)
            image[r * CELL:(r + 1) * CELL, c * CELL:(c + 1) * CELL] = colour
    image[::CELL, :] = 160
    image[:, ::CELL] = 160
    if state is not None:
        r, c = divmod(int(state), cols)
        y, x = np.ogrid[:CELL, :CELL]
        disc = (y - CELL / 2 + 0.5) ** 2 + (x - CELL / 2 + 0.5) ** 2 <= (CELL * 0.3) ** 2
        image[r * CELL:(r + 1) * CELL, c * CELL:(c + 1) * CELL][disc] = AGENT
    return image


def grid_text(map_lines, state):
    """The map with the agent's cell as "@", one line per row."""
    rows = [list(line) for line in map_lines]
    if state is not None:
        r, c = divmod(int(state), len(rows[0]))
        rows[r][c] = "@"
    return "\n".join("".join(row) for row in rows) + "\n"
