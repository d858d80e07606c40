#!/usr/bin/python3
"""Fixtures for core/train/split: PyTorch's own random_split, for several n, seeds and fractions.

    /usr/bin/python3 tools/train/make_split_fixtures.py > tests/data/train/split_fixtures.json

Each case holds the index lists random_split(range(n), fractions,
generator=torch.Generator().manual_seed(seed)) gives, so the C++ split is compared with
PyTorch itself, not with a re-implementation. The paper's case (3,750 recordings, seed 42,
0.7 / 0.1 / 0.2) is among them. Before writing, the script also checks the algorithm the C++
side implements (mt19937 init_genrand(seed & 0xffffffff); for i in 0..n-2: swap r[i] and
r[i + next32() % (n - i)]) against torch.randperm for every n up to 300 and a few seeds, and
fails if PyTorch takes another path for any of them.
"""
import json
import sys
import warnings

import torch
from torch.utils.data import random_split


def mt19937(seed):
    n = 624
    state = [0] * n
    state[0] = seed & 0xFFFFFFFF
    for i in range(1, n):
        state[i] = (1812433253 * (state[i - 1] ^ (state[i - 1] >> 30)) + i) & 0xFFFFFFFF
    index = [n]

    def next32():
        if index[0] >= n:
            for k in range(n):
                y = (state[k] & 0x80000000) | (state[(k + 1) % n] & 0x7FFFFFFF)
                state[k] = state[(k + 397) % n] ^ (y >> 1) ^ (0x9908B0DF if y & 1 else 0)
            index[0] = 0
        y = state[index[0]]
        index[0] += 1
        y ^= y >> 11
        y ^= (y << 7) & 0x9D2C5680
        y ^= (y << 15) & 0xEFC60000
        y ^= y >> 18
        return y

    return next32


def described_randperm(n, seed):
    next32 = mt19937(seed)
    r = list(range(n))
    for i in range(n - 1):
        z = next32() % (n - i)
        r[i], r[i + z] = r[i + z], r[i]
    return r


def check_algorithm():
    for seed in (0, 1, 42, 12345, 2**32 + 7):
        for n in list(range(0, 301)) + [3750]:
            torch_perm = torch.randperm(n, generator=torch.Generator().manual_seed(seed)).tolist()
            if torch_perm != described_randperm(n, seed):
                sys.exit(f"torch.randperm({n}) with seed {seed} differs from the described algorithm")


def main():
    check_algorithm()
    cases = []
    fraction_sets = ([0.7, 0.1, 0.2], [0.8, 0.1, 0.1], [0.5, 0.25, 0.25], [0.6, 0.2, 0.2])
    for n in (0, 1, 2, 3, 5, 7, 10, 17, 100, 1001):
        for seed in (42, 0, 7, 2**32 + 5):
            for fractions in fraction_sets[: 1 if seed != 42 else len(fraction_sets)]:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")  # random_split warns about empty parts
                    parts = random_split(range(n), fractions, generator=torch.Generator().manual_seed(seed))
                cases.append({"n": n, "seed": seed, "fractions": fractions,
                              "parts": [list(p.indices) for p in parts]})
    parts = random_split(range(3750), [0.7, 0.1, 0.2], generator=torch.Generator().manual_seed(42))
    cases.append({"n": 3750, "seed": 42, "fractions": [0.7, 0.1, 0.2], "parts": [list(p.indices) for p in parts]})
    json.dump({"generator": f"tools/train/make_split_fixtures.py, torch {torch.__version__}", "cases": cases},
              sys.stdout, separators=(",", ":"))
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
