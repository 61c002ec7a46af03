#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
#
# Reference for world_gamma_one_test.cpp: run with python3, no packages needed. It reads the world files itself
# and implements the transition rule of docs/world-format.md on its own (jumps, edges, slip, wind, cliffs,
# arrival rewards), then computes at gamma = 1:
#   - the equiprobable random policy's values by an exact linear solve in rational numbers (Gaussian
#     elimination over the cells that are neither walls nor terminals nor dead ends), a second method beside
#     value iteration;
#   - the optimal values by value iteration in double precision until the residual is below 1e-14.
# Prints
#   cliff random V(start) = -65375.0000000 (exactly -1046000/16)
#   windy random V(start) = ...
#   frozenlake-4x4 optimal V(start) = 0.8235294118
import json
import sys
from fractions import Fraction
from pathlib import Path

WORLDS = Path(__file__).resolve().parents[2] / "worlds"
UP, DOWN, LEFT, RIGHT = range(4)
NAMES = ["up", "down", "left", "right"]
DELTA = [(-1, 0), (1, 0), (0, -1), (0, 1)]


def load(name):
    w = json.loads((WORLDS / f"{name}.world.json").read_text())
    rows, cols = w["rows"], w["cols"]
    cells = [list(line) for line in w.get("map", ["." * cols] * rows)]
    start = next(((r, c) for r in range(rows) for c in range(cols) if cells[r][c] == "S"), (0, 0))
    rewards = {a: w.get("rewards", {}).get(NAMES[a], [[0] * cols] * rows) for a in range(4)}
    arrive = w.get("arrive", [[0] * cols for _ in range(rows)])
    jumps = {tuple(j["from"]): (tuple(j["to"]), j.get("reward", 0)) for j in w.get("jumps", [])}
    return dict(rows=rows, cols=cols, cells=cells, start=start, rewards=rewards, arrive=arrive, jumps=jumps,
                edges=w.get("edges", "block"), slip=Fraction(str(w.get("slip", 0))), wind=w.get("wind", [0] * cols))


def open_cell(w, r, c):
    return 0 <= r < w["rows"] and 0 <= c < w["cols"] and w["cells"][r][c] != "#"


def actions(w, s):
    r, c = s
    if s in w["jumps"]:
        return [0, 1, 2, 3]
    if w["cells"][r][c] in "#T":
        return []
    if w["edges"] == "bounce":
        return [0, 1, 2, 3]
    return [a for a in range(4) if open_cell(w, r + DELTA[a][0], c + DELTA[a][1])]


def landing(w, s, direction):
    r, c = s
    nr, nc = r + DELTA[direction][0], c + DELTA[direction][1]
    if not open_cell(w, nr, nc):
        nr, nc = r, c
    for _ in range(w["wind"][c]):  # pushed up by the column moved out of
        if not open_cell(w, nr - 1, nc):
            break
        nr -= 1
    return nr, nc


def outcomes(w, s, a):
    """[(probability, reward, next cell)] of action a in cell s."""
    if s in w["jumps"]:
        to, reward = w["jumps"][s]
        return [(Fraction(1), Fraction(str(reward)), to)]
    slip = w["slip"]
    perpendicular = [LEFT, RIGHT] if a in (UP, DOWN) else [UP, DOWN]
    moves = [(1 - slip, a)] + [(slip / 2, b) for b in perpendicular]
    result = []
    for p, direction in moves:
        if p == 0:
            continue
        at = landing(w, s, direction)
        reward = Fraction(str(w["rewards"][a][s[0]][s[1]])) + Fraction(str(w["arrive"][at[0]][at[1]]))
        nxt = w["start"] if w["cells"][at[0]][at[1]] == "C" else at
        result.append((p, reward, nxt))
    return result


def random_policy_values(w):
    """Exact V of the equiprobable random policy at gamma = 1: (I - P) V = r over the cells with actions."""
    cells = [(r, c) for r in range(w["rows"]) for c in range(w["cols"]) if actions(w, (r, c))]
    index = {s: i for i, s in enumerate(cells)}
    n = len(cells)
    A = [[Fraction(0)] * n + [Fraction(0)] for _ in range(n)]
    for s, i in index.items():
        acts = actions(w, s)
        A[i][i] += 1
        for a in acts:
            for p, reward, nxt in outcomes(w, s, a):
                q = p / len(acts)
                A[i][n] += q * reward
                if nxt in index:  # terminals and dead ends are worth 0
                    A[i][index[nxt]] -= q
    for col in range(n):  # Gauss-Jordan with exact arithmetic
        pivot = next(r for r in range(col, n) if A[r][col] != 0)
        A[col], A[pivot] = A[pivot], A[col]
        inv = 1 / A[col][col]
        A[col] = [x * inv for x in A[col]]
        for r in range(n):
            if r != col and A[r][col] != 0:
                f = A[r][col]
                A[r] = [x - f * y for x, y in zip(A[r], A[col])]
    return {s: A[i][n] for s, i in index.items()}


def optimal_values(w):
    cells = [(r, c) for r in range(w["rows"]) for c in range(w["cols"])]
    model = {s: {a: [(float(p), float(rw), nxt) for p, rw, nxt in outcomes(w, s, a)] for a in actions(w, s)}
             for s in cells}
    V = {s: 0.0 for s in cells}
    while True:
        new = {s: max((sum(p * (rw + V[nxt]) for p, rw, nxt in outs) for outs in model[s].values()), default=0.0)
               for s in cells}
        residual = max(abs(new[s] - V[s]) for s in cells)
        V = new
        if residual < 1e-14:
            return V


def main():
    for name in ["cliff", "windy"]:
        w = load(name)
        v = random_policy_values(w)[w["start"]]
        print(f"{name} random V(start) = {float(v):.7f} (exactly {v})")
    w = load("frozenlake-4x4")
    print(f"frozenlake-4x4 optimal V(start) = {optimal_values(w)[w['start']]:.10f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
