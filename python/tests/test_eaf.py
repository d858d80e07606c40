"""aubs.eaf: ELAN files read, built and written back by the studio's own reader and writer."""

import pytest

import aubs
from conftest import DATA


def test_read_tiers():
    annotations = aubs.eaf.read(DATA / "annotation" / "elan_session.eaf")
    assert len(annotations.tiers) > 0 and len(annotations) > 0
    rows = annotations.tier(annotations.tiers[0])
    assert all(0 <= start <= end for start, end, _, _ in rows)
    with pytest.raises(KeyError):
        annotations.tier("no such tier")


def test_round_trip(tmp_path):
    built = aubs.eaf.Annotations()
    built.add_tier("speech", [(0.5, 1.25, "talk"), (2.0, 3.0, "talk", "loud")])
    path = tmp_path / "built.eaf"
    aubs.eaf.write(built, path)
    back = aubs.eaf.read(path)
    assert back.tiers == ["speech"]
    assert back.tier("speech") == [(0.5, 1.25, "talk", ""), (2.0, 3.0, "talk", "loud")]
    pandas = pytest.importorskip("pandas")
    assert list(back.to_pandas()["label"]) == ["talk", "talk"]


def test_bad_eaf_names_the_file(tmp_path):
    bad = tmp_path / "bad.eaf"
    bad.write_text("<ANNOTATION_DOCUMENT><TIME_ORDER><TIME_SLOT")
    with pytest.raises(aubs.FileError) as caught:
        aubs.eaf.read(bad)
    assert caught.value.path == str(bad)
    with pytest.raises(ValueError, match="0 <= start <= end"):
        aubs.eaf.Annotations().add_tier("x", [(2.0, 1.0, "bad")])
