"""aubs.split against PyTorch's own random_split (tests/data/train/split_fixtures.json, made by
tools/train/make_split_fixtures.py with python3-torch), and aubs.train on generated pairs: the
epochs reach the callback, the model loads and predicts."""

import json

import numpy as np
import pytest

import aubs
from conftest import DATA

AUS = ["AU01_r", "AU02_r", "AU04_r", "AU05_r", "AU06_r", "AU07_r", "AU09_r", "AU10_r", "AU12_r", "AU14_r",
       "AU15_r", "AU17_r", "AU20_r", "AU23_r", "AU25_r", "AU26_r", "AU45_r"]


def test_split_equals_pytorch():
    cases = json.loads((DATA / "train" / "split_fixtures.json").read_text())["cases"]
    checked = 0
    for case in cases:
        n, seed, fractions = case["n"], case["seed"], case["fractions"]
        if n < 3 or any(len(p) == 0 for p in case["parts"]):
            continue  # aubs.split refuses an empty part: a training run needs all three
        keys = [f"p{i:05d}!high!s" for i in range(n)]  # already in sorted order: index i is key i
        got = aubs.split(keys, seed=seed, fractions=fractions)
        want = [[keys[i] for i in part] for part in case["parts"]]
        assert [got["train"], got["validation"], got["test"]] == want, (n, seed)
        checked += 1
    assert checked > 10


def test_paper_counts_and_participants():
    keys = [f"P{p:02d}!{v}!s{s:03d}" for p in range(30) for v in ("high", "low", "normal", "muffled")
            for s in range(32)][:3750]
    parts = aubs.split(keys)
    assert [len(parts[k]) for k in ("train", "validation", "test")] == [2625, 375, 750]
    by = aubs.split(keys, by="participant")
    speakers = [{k.split("!")[0] for k in by[p]} for p in ("train", "validation", "test")]
    assert not (speakers[0] & speakers[1] or speakers[0] & speakers[2] or speakers[1] & speakers[2])
    with pytest.raises(ValueError):
        aubs.split(["a!b!c", "a!b!c", "d!e!f"])


@pytest.fixture(scope="module")
def pairs(tmp_path_factory):
    """20 corrected pairs as `aubs lag --export-aligned` writes them: targets a smooth function of the AUs."""
    from conftest import SOURCE
    tmp_path = tmp_path_factory.mktemp("train")
    names = aubs.read(SOURCE / "tests" / "data" / "align" / "pairs" / "arkit" / "p01" / "csv_whole" / "individual"
                      / "p01_ita_high_EMOTION100_001_whole.csv").channels[:52]
    header52 = [n[0].upper() + n[1:] for n in names]
    rng = np.random.default_rng(0)
    mix = rng.normal(0, 0.5, (17, 52))
    for sub in ("au", "ground_truth"):
        (tmp_path / "pairs" / sub).mkdir(parents=True)
    for i in range(20):
        key = f"P{i % 4}!high!s{i:03d}"
        x = np.clip(np.cumsum(rng.normal(0, 0.05, (60, 17)), axis=0) % 1, 0, 1)
        y = 1 / (1 + np.exp(-(x @ mix)))
        for sub, cols, values in (("au", AUS, x), ("ground_truth", header52, y)):
            lines = [",".join(cols)] + [",".join(f"{v:.6f}" for v in row) for row in values]
            (tmp_path / "pairs" / sub / f"{key}.csv").write_text("\n".join(lines) + "\n")
    return tmp_path / "pairs"


def test_train_writes_a_model_that_predicts(pairs, tmp_path):
    rng = np.random.default_rng(1)
    epochs = []
    out = aubs.train(pairs=str(pairs), out=str(tmp_path / "model.pth"), hidden=8, batch=4, epochs=3,
                     patience=3, on_epoch=epochs.append)
    assert [e["epoch"] for e in epochs] == [0, 1, 2]
    assert all(np.isfinite(e["train_loss"]) and e["validation_loss"] > 0 for e in epochs)
    assert not out["cancelled"]
    model = aubs.Model.load(out["manifest"])
    au = aubs.Track.from_numpy(rng.random((30, 17), dtype=np.float32) * 5, AUS, kind="action_units")
    pred = model.predict(au)
    assert pred.values.shape == (30, 52)
    with pytest.raises(ValueError, match="pairs="):
        aubs.train(out=str(tmp_path / "x.pth"))


def test_callback_error_stops_training(pairs, tmp_path):
    seen = []

    def stop(epoch):
        seen.append(epoch["epoch"])
        raise RuntimeError("enough")
    with pytest.raises(RuntimeError, match="enough"):
        aubs.train(pairs=str(pairs), out=str(tmp_path / "m.pth"), hidden=8, epochs=5, patience=5, on_epoch=stop)
    assert seen == [0]
    assert not (tmp_path / "m.pth").exists()  # nothing written in place of the output
    with pytest.raises(aubs.FileError):
        aubs.train(pairs=str(tmp_path / "absent"), out=str(tmp_path / "m.pth"), epochs=2)
