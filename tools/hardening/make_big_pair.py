#!/usr/bin/python3
"""Writes a ground-truth / prediction pair of N rows in the paper's 52-column layout, for the
memory probe of docs/hardening.md ("The probe"): DIR/gt/<key>.csv and DIR/pred/_pred_<key>.csv.

    tools/hardening/make_big_pair.py /tmp/big 1000000

Rows are a 1,000-row block of random weights in [0, 1] repeated (the prediction's block is the
ground truth's plus noise), so a million rows take seconds to write.
"""
import os
import sys

import numpy as np

NAMES = ("EyeBlinkLeft EyeLookDownLeft EyeLookInLeft EyeLookOutLeft EyeLookUpLeft EyeSquintLeft EyeWideLeft "
         "EyeBlinkRight EyeLookDownRight EyeLookInRight EyeLookOutRight EyeLookUpRight EyeSquintRight EyeWideRight "
         "JawForward JawRight JawLeft JawOpen MouthClose MouthFunnel MouthPucker MouthRight MouthLeft MouthSmileLeft "
         "MouthSmileRight MouthFrownLeft MouthFrownRight MouthDimpleLeft MouthDimpleRight MouthStretchLeft "
         "MouthStretchRight MouthRollLower MouthRollUpper MouthShrugLower MouthShrugUpper MouthPressLeft "
         "MouthPressRight MouthLowerDownLeft MouthLowerDownRight MouthUpperUpLeft MouthUpperUpRight BrowDownLeft "
         "BrowDownRight BrowInnerUp BrowOuterUpLeft BrowOuterUpRight CheekPuff CheekSquintLeft CheekSquintRight "
         "NoseSneerLeft NoseSneerRight TongueOut").split()


def write(path, block, rows):
    text = "\n".join(",".join(f"{v:.4f}" for v in row) for row in block) + "\n"
    with open(path, "w") as f:
        f.write(",".join(NAMES) + "\n")
        for _ in range(rows // len(block)):
            f.write(text)


def main():
    out, rows = sys.argv[1], int(sys.argv[2])
    rng = np.random.default_rng(18)
    gt = rng.random((1000, len(NAMES)))
    pred = np.clip(gt + rng.normal(0, 0.05, gt.shape), 0, 1)
    os.makedirs(os.path.join(out, "gt"), exist_ok=True)
    os.makedirs(os.path.join(out, "pred"), exist_ok=True)
    write(os.path.join(out, "gt", "big.csv"), gt, rows)
    write(os.path.join(out, "pred", "_pred_big.csv"), pred, rows)


if __name__ == "__main__":
    main()
