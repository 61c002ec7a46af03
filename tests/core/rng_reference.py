#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# An independent implementation of the seeding and xoshiro128** generator of
# core/rng.cpp, from the published algorithm, to pin its first outputs.
M = 0xFFFFFFFF

def mix(h):
    h ^= h >> 16; h = (h * 0x85EBCA6B) & M
    h ^= h >> 13; h = (h * 0xC2B2AE35) & M
    h ^= h >> 16; return h

def rotl(x, k):
    return ((x << k) | (x >> (32 - k))) & M

def stream(seed, n):
    s = [mix((seed + 0x9E3779B9 * (i + 1)) & M) for i in range(4)]
    out = []
    for _ in range(n):
        out.append((rotl((s[1] * 5) & M, 7) * 9) & M)
        t = (s[1] << 9) & M
        s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3]; s[2] ^= t
        s[3] = rotl(s[3], 11)
    return out

if __name__ == "__main__":
    print(", ".join("%du" % v for v in stream(1, 8)))
