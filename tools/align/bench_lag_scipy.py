#!/usr/bin/python3
"""Side-by-side benchmark peer of bench/align/bench_align_lag: runs the paper's lag measurement
(paper_lag.py: pandas + SciPy exactly as the notebook) on the signals the C++ benchmark wrote
and prints the time of the computation (not of reading; wall and CPU seconds, the latter
meaningful on a shared machine) and every result, as JSON on stdout.

Input: a binary file of records <int32 n><int32 m><n float32 AU26_r><m float32 JawOpen>."""

import json
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from paper_lag import paper_lag  # noqa: E402
from blas_info import blas_info  # noqa: E402  (tools/blas_info.py)


def read_signals(path):
    data = open(path, "rb").read()
    pos, out = 0, []
    while pos < len(data):
        n, m = np.frombuffer(data, np.int32, 2, pos)
        pos += 8
        au = np.frombuffer(data, np.float32, n, pos).astype(np.float64)
        pos += 4 * int(n)
        bs = np.frombuffer(data, np.float32, m, pos).astype(np.float64)
        pos += 4 * int(m)
        out.append((au, bs))
    return out


def main():
    signals = read_signals(sys.argv[1])
    start, cpu = time.perf_counter(), time.process_time()
    results = [paper_lag(au, bs) for au, bs in signals]
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    json.dump({"seconds": seconds, "cpu_seconds": cpu, "recordings": len(signals),
               "max_lag": [lag for _, lag in results], "max_corr": [corr for corr, _ in results],
               "blas": blas_info()}, sys.stdout)


if __name__ == "__main__":
    main()
