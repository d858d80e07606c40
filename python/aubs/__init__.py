"""aubs-studio's core in Python: the readers that know every format quirk, the paper's lag and
metrics, inference with the paper's GRU, and ELAN files, with NumPy in and out.

    >>> import aubs
    >>> au = aubs.read("P1!high!vowel_4!10-00-00-00.csv")      # OpenFace; format detected
    >>> gt = aubs.read("P1_vowel_high_vowel_4_whole.csv")      # Live Link Face
    >>> est = aubs.lag(au, gt)                                  # the paper's method exactly
    >>> au_in, shapes = aubs.correct(au, gt, est.max_lag)       # the training pair
    >>> pred = aubs.Model.load("GRUNetPack_RMSELoss_whole.pth").predict(au)
    >>> aubs.metrics(gt, pred)["r2"]
    >>> parts = aubs.split(keys)                                # the paper's split, PyTorch-exact
    >>> aubs.train(pairs="aligned/", out="mine.pth", epochs=50)  # as `aubs train`

Every call that reads files or computes releases the GIL; read_many, lag_table, metrics_folder
and Model.predict_many run on the library's own threads. Bad input raises aubs.FileError (a
ValueError) with .path, .line and .column; see docs/python.md.
"""

from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple, Union

from . import _aubs
from ._aubs import FileError, Model, Stream, Track, eaf, read, read_many, split, train

__version__ = _aubs.__version__
__all__ = [
    "FileError", "Track", "read", "read_many", "LagEstimate", "lag", "lag_table", "correct",
    "metrics", "metrics_folder", "Model", "Stream", "eaf", "split", "train",
]


@dataclass(frozen=True)
class LagEstimate:
    """The lag of an ARKit track against an OpenFace track (docs/align.md). max_lag and max_corr
    are the paper's; offset_seconds is what to give the ARKit track on the timeline."""

    method: str
    max_lag: int
    lag_samples: float
    max_corr: float
    delay_seconds: float
    offset_seconds: float
    peak_ncc: float
    peak_ratio: float
    reference_rate: float
    target_rate: float
    reference_samples: int
    target_samples: int
    lag_rate: float


TrackLike = Union[Track, str]


def lag(openface: TrackLike, arkit: TrackLike, method: str = "paper") -> LagEstimate:
    """Lag between AU26 and jawOpen: method "paper" (the paper's au_bs_lagMeasure exactly),
    "ncc" or "ncc-time". Tracks or paths."""
    return LagEstimate(**_aubs._lag(openface, arkit, method))


def lag_table(openface_dir: str, arkit_dir: str, method: str = "paper", jobs: int = 0) -> List[dict]:
    """The paper's lag table of two folders, paired by key as `aubs lag` pairs them: one dict
    per pair (the LagEstimate fields, key, paths, outlier, error)."""
    return _aubs._lag_table(str(openface_dir), str(arkit_dir), method, jobs)


def correct(openface: TrackLike, arkit: TrackLike, lag: Union[int, LagEstimate]) -> Tuple[Track, Track]:
    """The paper's correction: (the 17 AU intensities / 5, the 52 blend shapes), smoothed and cut
    by the lag, frames paired by index: the model's training pair."""
    max_lag = lag.max_lag if isinstance(lag, LagEstimate) else int(lag)
    return _aubs._correct(openface, arkit, max_lag)


def metrics(gt: TrackLike, pred: TrackLike, mode: str = "paper", threshold: float = 0.0,
            offset: float = 0.0) -> dict:
    """The paper's metrics of one recording (RMSE, MAE, R2, cosine, activation precision and
    recall, pooled and per shape in "shapes"). mode "paper" pairs frames by index as the paper;
    "time" interpolates the prediction at the ground truth's times (offset added to its times)."""
    return _aubs._metrics(gt, pred, mode, threshold, offset)


def metrics_folder(gt: str, pred: Union[str, Dict[str, str]], mode: str = "paper", threshold: float = 0.0,
                   offset: float = 0.0, bootstrap: int = 2000, seed: int = 42, jobs: int = 0,
                   per_shape: bool = False) -> dict:
    """The metrics of a data set, as `aubs metrics --json` prints them: pred is a folder (or
    file) or {name: folder} for several prediction sets, paired with gt by recording key."""
    sets = list(pred.items()) if isinstance(pred, dict) else [("prediction", str(pred))]
    return _aubs._metrics_folder(str(gt), [(str(k), str(v)) for k, v in sets], mode, threshold, offset,
                                 bootstrap, seed, jobs, per_shape)


def _track_to_pandas(self, index: str = "time"):
    """A pandas DataFrame of the values, one column per channel, indexed by time in seconds
    (index="time") or by frame; a "valid" column holds the validity. Needs pandas."""
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ImportError("Track.to_pandas needs pandas (Debian: python3-pandas)") from e
    frame = pandas.DataFrame(self.values, columns=self.channels, copy=True)
    if index == "time":
        frame.index = pandas.Index(self.timestamps, name="time")
    elif index != "frame":
        raise ValueError("index must be 'time' or 'frame'")
    frame["valid"] = self.valid
    return frame


def _annotations_to_pandas(self):
    """The annotations as a DataFrame: tier, start, end, label, text. Needs pandas."""
    import pandas
    rows = [(t, *a) for t in self.tiers for a in self.tier(t)]
    return pandas.DataFrame(rows, columns=["tier", "start", "end", "label", "text"])


Track.to_pandas = _track_to_pandas
eaf.Annotations.to_pandas = _annotations_to_pandas
