"""Bad input raises aubs.FileError (a ValueError) naming the file, line and column; the
interpreter never crashes."""

import pytest

import aubs


def test_bad_cell_names_file_line_and_column(tmp_path):
    bad = tmp_path / "bad.csv"
    header = "frame, face_id, timestamp, confidence, success, AU01_r, AU02_r"
    bad.write_text(f"{header}\n1, 0, 0.000, 0.98, 1, 0.5, 0.2\n2, 0, 0.017, 0.98, 1, oops, 0.2\n")
    with pytest.raises(aubs.FileError) as caught:
        aubs.read(bad)
    e = caught.value
    assert isinstance(e, ValueError)
    assert e.path == str(bad) and e.line == 3 and e.column > 0
    assert str(e).startswith(f"{bad}:3:")


def test_missing_file_and_unknown_format(tmp_path):
    with pytest.raises(aubs.FileError) as caught:
        aubs.read(tmp_path / "absent.csv")
    assert caught.value.path.endswith("absent.csv")
    with pytest.raises(ValueError, match="not a track format"):
        aubs.read(tmp_path / "x.csv", format="excel")


def test_read_many_names_the_bad_file(tmp_path):
    good = tmp_path / "good.csv"
    good.write_text("jawOpen,mouthClose\n0.1,0.2\n0.3,0.4\n")
    bad = tmp_path / "empty.csv"
    bad.write_text("")
    with pytest.raises(aubs.FileError) as caught:
        aubs.read_many([good, bad])
    assert caught.value.path == str(bad)


def test_wrong_arguments_are_python_errors():
    with pytest.raises(TypeError):
        aubs.lag(42, 43)
    with pytest.raises(ValueError, match="method must be"):
        aubs.lag("a.csv", "b.csv", method="magic")
