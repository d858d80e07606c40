"""aubs.Model: the committed GRUNetPack checkpoints (tests/data/infer, outputs made by PyTorch)
predicted through aubs equal PyTorch's; predict_many equals predict; the streaming step equals
the whole-sequence prediction."""

import json

import numpy as np
import pytest

import aubs
from conftest import DATA

INFER = DATA / "infer"


def frames(path, rows):
    return np.fromfile(path, dtype="<f4").reshape(rows, -1)


def test_checkpoint_outputs_equal_pytorch():
    model = aubs.Model.load(str(INFER / "gru_h128.pth"), "GRUNetPack")
    assert model.architecture == "GRUNetPack" and len(model.inputs) == 17 and len(model.outputs) == 52
    for i in range(4):
        x = np.fromfile(INFER / f"input_{i}.f32", dtype="<f4").reshape(-1, 17)
        expected = np.fromfile(INFER / f"gru_h128_GRUNetPack_output_{i}.f32", dtype="<f4").reshape(len(x), 52)
        stream = model.stream()
        got = np.stack([stream.step(frame) for frame in x])
        assert np.allclose(got, expected, rtol=1e-4, atol=1e-5)


def test_predict_many_equals_predict_and_the_stream():
    model = aubs.Model.load("baseline")
    au = aubs.read(DATA / "real" / "openface" / "OpenFace_Test.csv")
    one = model.predict(au)
    many = model.predict_many([au, au], threads=2)
    assert all(np.array_equal(m.values, one.values) for m in many)
    prepared = model.prepare(au)
    stream = model.stream()
    stepped = np.stack([stream.step(f) for f in prepared])
    assert np.allclose(stepped, one.values, rtol=1e-5, atol=1e-6)


def test_bad_model_raises_file_error(tmp_path):
    evil = INFER / "evil_os_system.pth"
    with pytest.raises(aubs.FileError) as caught:
        aubs.Model.load(str(evil))
    assert caught.value.path == str(evil)
    with pytest.raises(ValueError, match="step takes one frame"):
        aubs.Model.load("baseline").stream().step(np.zeros(3, dtype=np.float32))
