"""aubs.read against the C++ command line's `aubs inspect --json` on every committed track file,
the NumPy views shared without a copy, from_numpy and to_pandas."""

import json

import numpy as np
import pytest

import aubs
from conftest import DATA

TRACK_FILES = sorted(
    p for p in DATA.rglob("*")
    if p.suffix in (".csv", ".npy", ".json") and "hardening" not in p.parts and p.name != "tc.csv"
    and p.name not in ("fixtures.json", "filters.json", "lag_signals.json", "pairs_expected.json")
)


def first_track(report):
    return report[0] if isinstance(report, list) else report


@pytest.mark.parametrize("path", TRACK_FILES, ids=lambda p: str(p.relative_to(DATA)))
def test_read_matches_inspect(path, cli):
    try:
        track = aubs.read(path)
    except aubs.FileError as e:
        # A file the readers refuse must be refused by the CLI too, with the same reason.
        done = __import__("subprocess").run([__import__("conftest").CLI, "inspect", str(path)],
                                            capture_output=True, text=True)
        assert done.returncode == 2 and e.message in done.stderr
        return
    info = first_track(cli.inspect(path))
    assert info["samples"] == len(track) == track.values.shape[0]
    assert info["channels"] == track.values.shape[1]
    assert info["channel_names"] == track.channels
    assert info["format"] == track.source["format"] and info["kind"] == track.kind
    assert track.rate == pytest.approx(info["rate_hz"], rel=1e-12)
    assert track.measured_rate == pytest.approx(info["measured_rate_hz"], rel=1e-12)
    assert track.timestamps[0] == pytest.approx(info["start_s"]) and track.timestamps[-1] == pytest.approx(info["end_s"])
    assert int(np.count_nonzero(~track.valid)) == info["invalid_samples"]


def test_values_are_shared_not_copied():
    track = aubs.read(DATA / "real" / "livelinkface" / "S07-001.csv")
    values = track.values
    assert values.dtype == np.float32 and values.flags.f_contiguous
    assert values.base is not None and not values.flags.writeable
    assert np.shares_memory(values, track.values)  # two views of the same C++ storage
    with pytest.raises(ValueError):
        values[0, 0] = 1.0
    del track  # the view keeps the track alive
    assert np.isfinite(values).any()


def test_from_numpy_round_trip():
    rng = np.random.default_rng(1)
    values = rng.random((90, 3), dtype=np.float32)
    track = aubs.Track.from_numpy(values, ["jawOpen", "mouthClose", "eyeBlinkLeft"], rate=30.0)
    assert np.array_equal(track.values, values)
    assert track.timestamps[-1] == pytest.approx(89 / 30)
    with pytest.raises(ValueError, match="3 columns but 2 channel names"):
        aubs.Track.from_numpy(values, ["jawOpen", "mouthClose"])


def test_to_pandas():
    pandas = pytest.importorskip("pandas")
    track = aubs.read(DATA / "real" / "openface" / "OpenFace_Test.csv")
    frame = track.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns[:-1]) == track.channels and frame.index.name == "time"
    assert np.array_equal(frame["valid"].to_numpy(), track.valid)


def test_read_many_equals_read():
    paths = [p for p in TRACK_FILES if "livelinkface" in p.parts]
    many = aubs.read_many(paths, jobs=2)
    for path, track in zip(paths, many):
        assert np.array_equal(track.values, aubs.read(path).values, equal_nan=True)


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    """One file of each generated format: the paper's plain 52-column CSV and an EmoTalk .npy."""
    folder = tmp_path_factory.mktemp("formats")
    rng = np.random.default_rng(2)
    names = ["EyeBlinkLeft", "JawOpen", "MouthClose"]
    plain = folder / "plain.csv"
    plain.write_text(",".join(names) + "\n" + "\n".join(",".join(f"{v:.6f}" for v in row)
                                                       for row in rng.random((40, 3))) + "\n")
    npy = folder / "emotalk.npy"
    np.save(npy, rng.random((30, 52)).astype(np.float32))
    alphabetical = sorted(aubs.read(npy).channels)  # MediaPipe's 51: ARKit's names without tongueOut
    mp_names = ["_neutral"] + [n for n in alphabetical if n != "tongueOut"]
    mp_csv = folder / "mediapipe.csv"
    mp_csv.write_text("timestamp_ms," + ",".join(mp_names) + "\n" + "\n".join(
        f"{40 * i}," + ",".join(f"{v:.8g}" for v in rng.random(len(mp_names))) for i in range(25)) + "\n")
    mp_json = folder / "mediapipe.json"
    mp_json.write_text(json.dumps([{"timestamp_ms": 40 * i, "blendshapes": [
        {"category_name": n, "score": float(v)} for n, v in zip(mp_names, rng.random(len(mp_names)))]}
        for i in range(12)]))
    a2f = folder / "audio2face.json"
    a2f.write_text(json.dumps({"exportFps": 60, "trackPath": "/World/audio.wav", "numPoses": 3, "numFrames": 8,
                               "facsNames": ["eyeBlinkLeft", "jawOpen", "mouthSmileLeft"],
                               "weightMat": rng.random((8, 3)).round(4).tolist()}))
    return [plain, npy, mp_csv, mp_json, a2f]


def test_generated_formats_match_inspect(generated, cli):
    for path in generated:
        track = aubs.read(path)
        info = first_track(cli.inspect(path))
        assert (info["samples"], info["channels"], info["format"]) == (len(track), len(track.channels), track.source["format"])
        assert info["channel_names"] == track.channels
        assert track.rate == pytest.approx(info["rate_hz"])
    assert [aubs.read(p).source["format"] for p in generated] == [
        "plain", "emotalk-npy", "mediapipe-csv", "mediapipe-json", "audio2face-json"]
