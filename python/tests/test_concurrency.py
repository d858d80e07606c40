"""Calls from many Python threads at once (the GIL is released inside): the same results as one
after another, no crash."""

from concurrent.futures import ThreadPoolExecutor

import numpy as np

import aubs
from conftest import DATA

PAIRS = DATA / "align" / "pairs"


def one_pair_lag(paths):
    return aubs.lag(*paths).max_lag


def test_parallel_reads_and_lags_equal_sequential():
    openface = sorted((PAIRS / "openface").glob("*.csv"))
    arkit = sorted((PAIRS / "arkit").rglob("*.csv"))
    files = openface + arkit
    sequential = [aubs.read(p).values.copy() for p in files]
    with ThreadPoolExecutor(max_workers=8) as pool:
        parallel = list(pool.map(lambda p: aubs.read(p).values, files * 4))
    for i, v in enumerate(parallel):
        assert np.array_equal(v, sequential[i % len(files)], equal_nan=True)
    rows = aubs.lag_table(PAIRS / "openface", PAIRS / "arkit")
    pairs = [(r["openface_path"], r["arkit_path"]) for r in rows]
    with ThreadPoolExecutor(max_workers=8) as pool:
        lags = list(pool.map(one_pair_lag, pairs * 4))
    assert lags == [r["max_lag"] for r in rows] * 4
