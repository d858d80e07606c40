#!/usr/bin/python3
"""Benchmark of the aubs Python module beside the notebook's tools, in one run (docs/python.md):

1. aubs.read_many of 1,500 paper-shaped CSVs (750 ground truth + 750 predictions, 52 columns of
   float32 in shortest form, ~35% exact zeros, 300-1,200 rows) against pandas.read_csv one by one;
2. aubs.lag over 3,750 recordings against the paper's notebook code (tools/align/paper_lag.py:
   pandas rolling + SciPy savgol_filter and correlate), on the same signals, computation only;
3. the cost of crossing into Python per call (a call that does nothing else: Track.rate).

    env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE PYTHONPATH=build/release/python \\
        /usr/bin/python3 tools/python/bench_python.py [--files 1500] [--recordings 3750] [--jobs 2]

OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE are set on some machines and slow OpenBLAS (NumPy, SciPy)
2-3x: unset them for the peers, as above; the kernel OpenBLAS ran is printed (threadpoolctl).
"""

import argparse
import os
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "align"))
from paper_lag import paper_lag  # noqa: E402

import aubs  # noqa: E402

NAMES = ["EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeSquintLeft",
         "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight",
         "EyeSquintRight", "EyeWideRight", "JawForward", "JawRight", "JawLeft", "JawOpen", "MouthClose", "MouthFunnel",
         "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft",
         "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft", "MouthStretchRight",
         "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper", "MouthPressLeft", "MouthPressRight",
         "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft",
         "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft",
         "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut"]


def openblas_kernel():
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return "unknown (python3-threadpoolctl missing)"
    infos = [i for i in threadpool_info() if i.get("internal_api") == "openblas"]
    return ", ".join(f"{i.get('architecture')} ({i.get('num_threads')} threads)" for i in infos) or "no OpenBLAS"


def write_paper_files(folder, count, rng):
    paths = []
    header = ",".join(NAMES) + "\n"
    for i in range(count):
        rows = int(rng.integers(300, 1201))
        values = rng.random((rows, 52), dtype=np.float32) * np.float32(0.3)
        values[rng.random((rows, 52)) < 0.35] = 0
        path = os.path.join(folder, f"{i:05d}.csv")
        # %.9g: float32 printed to the 9 digits that round-trip it, like the paper's files.
        np.savetxt(path, values, fmt="%.9g", delimiter=",", header=header.strip(), comments="")
        paths.append(path)
    return paths


def jaw_signals(count, rng):
    """AU26_r (0-5, 2 decimals) and JawOpen pairs with a lag of 17-33 frames, like the data set."""
    out = []
    for _ in range(count):
        m = int(rng.integers(300, 1201))
        d = int(rng.integers(17, 34))
        jaw = np.clip(np.convolve(rng.random(m + 20), np.ones(20) / 20, mode="same")[:m] * 1.4 - 0.3, 0, 1)
        n = m - d
        au = np.round(np.clip(5 * jaw[d:d + n] + rng.normal(0, 0.05, n), 0, 5) * 100) / 100
        out.append((au.astype(np.float32), jaw.astype(np.float32)))
    return out


def best_of(repeat, fn):
    times = []
    result = None
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return min(times), result


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--files", type=int, default=1500)
    parser.add_argument("--recordings", type=int, default=3750)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    import pandas
    print(f"aubs {aubs.__version__}; pandas {pandas.__version__}; NumPy {np.__version__}; OpenBLAS: {openblas_kernel()}")
    print(f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')} "
          f"OPENBLAS_L2_SIZE={os.environ.get('OPENBLAS_L2_SIZE', '(unset)')}; load average {os.getloadavg()[0]:.1f}")
    rng = np.random.default_rng(42)

    with tempfile.TemporaryDirectory() as folder:
        paths = write_paper_files(folder, args.files, rng)
        megabytes = sum(os.path.getsize(p) for p in paths) / 1e6
        ours, tracks = best_of(args.repeat, lambda: aubs.read_many(paths, jobs=args.jobs))
        peer, frames = best_of(1, lambda: [pandas.read_csv(p) for p in paths])
        assert all(len(t) == len(f) for t, f in zip(tracks, frames))
        print(f"read {len(paths)} files ({megabytes:.0f} MB): aubs.read_many {ours:.3f} s ({args.jobs} threads), "
              f"pandas.read_csv {peer:.2f} s: {peer / ours:.1f}x")

    signals = jaw_signals(args.recordings, rng)
    pairs = [(aubs.Track.from_numpy(au[:, None], ["AU26_r"], rate=58.0, kind="action_units"),
              aubs.Track.from_numpy(jaw[:, None], ["jawOpen"], rate=60.0)) for au, jaw in signals]
    ours, lags = best_of(args.repeat, lambda: [aubs.lag(a, b).max_lag for a, b in pairs])
    peer, expected = best_of(1, lambda: [paper_lag(au.astype(np.float64), jaw.astype(np.float64))[1]
                                         for au, jaw in signals])
    same = sum(a == b for a, b in zip(lags, expected))
    print(f"lag of {args.recordings} recordings (computation): aubs.lag {ours:.3f} s (1 thread), "
          f"notebook pandas+SciPy {peer:.2f} s: {peer / ours:.1f}x; same max_lag for {same}/{len(lags)}")

    track = pairs[0][0]
    calls = 1_000_000
    start = time.perf_counter()
    for _ in range(calls):
        track.rate
    per_call = (time.perf_counter() - start) / calls
    start = time.perf_counter()
    for _ in range(calls):
        pass
    loop = (time.perf_counter() - start) / calls
    print(f"crossing into the module: {1e6 * (per_call - loop):.2f} us per call (Track.rate, loop removed)")


if __name__ == "__main__":
    main()
