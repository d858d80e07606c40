#!/usr/bin/python3
"""Side-by-side peer of bench_io: reads every CSV of a folder with pandas.read_csv, one after
another in this one process, and prints one JSON line {"files", "rows", "bytes", "seconds", "cpu_seconds"}.

Usage: pandas_load.py DIR   (bench/io/bench_io.cpp calls it on the files it generated)
The times (wall and this process's CPU) cover only the read_csv calls (not the interpreter's start or pandas' import).
"""
import glob
import json
import os
import sys
import time

import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from blas_info import blas_info  # noqa: E402  (tools/blas_info.py)


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    paths = sorted(glob.glob(os.path.join(sys.argv[1], "*.csv")))
    size = sum(os.path.getsize(p) for p in paths)
    rows = 0
    start, cpu_start = time.perf_counter(), time.process_time()
    for p in paths:
        rows += len(pd.read_csv(p))
    seconds, cpu_seconds = time.perf_counter() - start, time.process_time() - cpu_start
    print(json.dumps({"files": len(paths), "rows": rows, "bytes": size, "seconds": seconds, "cpu_seconds": cpu_seconds,
                      "blas": blas_info()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
