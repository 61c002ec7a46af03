# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
#
# Reference for world_oracle_books_test.cpp: run with python3, no packages needed.
# Prints 4x4 0.542026 and 8x8 0.414640.
# Independent value iteration with the Gymnasium FrozenLake-v1 dynamics
# (gymnasium/envs/toy_text/frozen_lake.py): slippery moves go to (a-1)%4, a, (a+1)%4
# with probability 1/3 each, actions LEFT=0 DOWN=1 RIGHT=2 UP=3, off-grid stays,
# reward 1 on reaching G, H and G absorbing.
MAPS = {"4x4": ["SFFF", "FHFH", "FFFH", "HFFG"],
        "8x8": ["SFFFFFFF", "FFFFFFFF", "FFFHFFFF", "FFFFFHFF", "FFFHFFFF", "FHHFFFHF", "FHFFHFHF", "FFFHFFFG"]}
def solve(desc, gamma):
    n = len(desc); m = len(desc[0])
    def inc(r, c, a):
        if a == 0: c = max(c - 1, 0)
        elif a == 1: r = min(r + 1, n - 1)
        elif a == 2: c = min(c + 1, m - 1)
        elif a == 3: r = max(r - 1, 0)
        return r, c
    P = {}
    for r in range(n):
        for c in range(m):
            s = r * m + c
            for a in range(4):
                li = []
                if desc[r][c] in "GH":
                    li.append((1.0, s, 0.0, True))
                else:
                    for b in [(a - 1) % 4, a, (a + 1) % 4]:
                        nr, nc = inc(r, c, b)
                        li.append((1.0 / 3.0, nr * m + nc, float(desc[nr][nc] == "G"), desc[nr][nc] in "GH"))
                P[(s, a)] = li
    V = [0.0] * (n * m)
    while True:
        delta = 0
        for s in range(n * m):
            q = [sum(p * (rew + (0 if done else gamma * V[ns])) for p, ns, rew, done in P[(s, a)]) for a in range(4)]
            v = max(q)
            delta = max(delta, abs(v - V[s])); V[s] = v
        if delta < 1e-13: break
    return V
for k, d in MAPS.items():
    V = solve(d, 0.99)
    print(k, "V*(start) gamma 0.99 =", "%.6f" % V[0])
