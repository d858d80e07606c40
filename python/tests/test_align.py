"""aubs.lag and aubs.lag_table against the paper's own computation (tools/align/paper_lag.py,
pandas + SciPy as the notebook calls them) and its committed fixtures; aubs.correct."""

import json
import sys

import numpy as np
import pytest

import aubs
from conftest import DATA, SOURCE

PAIRS = DATA / "align"
EXPECTED = json.loads((PAIRS / "pairs_expected.json").read_text())["pairs"]


@pytest.mark.parametrize("pair", EXPECTED, ids=lambda p: p["key"])
def test_paper_lag_equals_the_fixtures(pair):
    est = aubs.lag(PAIRS / pair["openface"], PAIRS / pair["arkit"], method="paper")
    assert isinstance(est, aubs.LagEstimate)
    assert est.max_lag == pair["max_lag"]
    assert est.max_corr == pytest.approx(pair["max_corr"], rel=1e-12)


def test_paper_lag_equals_scipy_now():
    scipy = pytest.importorskip("scipy")
    sys.path.insert(0, str(SOURCE / "tools" / "align"))
    from paper_lag import paper_lag
    for pair in EXPECTED:
        au = aubs.read(PAIRS / pair["openface"])
        arkit = aubs.read(PAIRS / pair["arkit"])
        corr, lag = paper_lag(au.values[:, au.channels.index("AU26_r")], arkit.values[:, arkit.channels.index("jawOpen")])
        est = aubs.lag(au, arkit)
        assert est.max_lag == lag
        assert est.max_corr == pytest.approx(corr, rel=1e-12)


def test_lag_table_equals_one_by_one():
    rows = aubs.lag_table(PAIRS / "pairs" / "openface", PAIRS / "pairs" / "arkit", jobs=2)
    assert [r["key"] for r in rows] == sorted(p["key"] for p in EXPECTED)
    by_key = {p["key"]: p for p in EXPECTED}
    for r in rows:
        assert r["error"] == ""
        assert r["max_lag"] == by_key[r["key"]]["max_lag"]


def test_correct_gives_the_training_pair():
    pair = EXPECTED[0]
    au, shapes = aubs.correct(PAIRS / pair["openface"], PAIRS / pair["arkit"], pair["max_lag"])
    assert au.values.shape[1] == 17 and shapes.values.shape[1] == 52
    assert len(au) == len(shapes)
    assert float(au.values.max()) <= 1.0  # intensities / 5
