"""aubs.metrics and aubs.metrics_folder: the paper's six test recordings give the paper's
reference means (../shared/data/paper), and generated pairs equal the numpy reference of
tools/metrics/reference_metrics.py."""

import json
import subprocess
import sys

import numpy as np
import pytest

import aubs
from conftest import SOURCE, require_shared

NAMES = ["EyeBlinkLeft", "JawOpen", "MouthClose", "MouthFunnel"]


def write_pair(folder, key, rng, frames):
    gt = rng.random((frames, len(NAMES))).astype(np.float32)
    gt[gt < 0.3] = 0
    pred = np.clip(gt + rng.normal(0, 0.05, gt.shape), 0, 1).astype(np.float32)
    pred[pred < 0.25] = 0
    for sub, name, values in (("gt", f"{key}.csv", gt), ("pred", f"_pred_{key}.csv", pred)):
        (folder / sub).mkdir(exist_ok=True)
        lines = [",".join(NAMES)] + [",".join(repr(float(v)) for v in row) for row in values]
        (folder / sub / name).write_text("\n".join(lines) + "\n")


def test_paper_six_recordings_give_the_reference_means():
    root = require_shared("data/paper/whole_test_dataset").parent
    result = aubs.metrics_folder(root / "whole_test_dataset", {"GRUNetPack": root / "GRUNetPack_RMSELoss_whole"},
                                 bootstrap=0)
    mean = result["mean"]["GRUNetPack"] if "GRUNetPack" in result["mean"] else result["mean"]
    assert len(result["recordings"]) == 6
    assert f"{mean['rmse']:.4f}" == "0.0340"
    assert f"{mean['r2']:.3f}" == "0.519"
    assert f"{mean['precision']:.3f}" == "0.809"
    assert f"{mean['recall']:.3f}" == "0.774"


def test_equals_numpy_reference(tmp_path):
    rng = np.random.default_rng(3)
    for i in range(5):
        write_pair(tmp_path, f"P{i}!high!vowel_{i}", rng, 80 + 10 * i)
    reference = json.loads(subprocess.run(
        [sys.executable, str(SOURCE / "tools" / "metrics" / "reference_metrics.py"), str(tmp_path / "gt"),
         str(tmp_path / "pred")], capture_output=True, text=True, check=True).stdout)
    folder = aubs.metrics_folder(tmp_path / "gt", tmp_path / "pred", bootstrap=0)
    ours = {r["key"]: r for r in folder["recordings"]}
    for ref in reference["recordings"]:
        one = aubs.metrics(tmp_path / "gt" / f"{ref['key']}.csv", tmp_path / "pred" / f"_pred_{ref['key']}.csv")
        for m in ("rmse", "mae", "r2", "cosine", "precision", "recall"):
            assert one[m] == pytest.approx(ref[m], rel=1e-9, abs=1e-12), m
            assert ours[ref["key"]][m] == pytest.approx(ref[m], rel=1e-9, abs=1e-12), m


def test_arrays_from_a_notebook():
    rng = np.random.default_rng(5)
    gt = rng.random((120, 2), dtype=np.float32)
    pred = gt + np.float32(0.1)
    names = ["jawOpen", "mouthClose"]
    scores = aubs.metrics(aubs.Track.from_numpy(gt, names), aubs.Track.from_numpy(pred, names))
    assert scores["frames"] == 120
    assert scores["mae"] == pytest.approx(0.1, rel=1e-5)
    assert set(scores["shapes"]) == set(names)
