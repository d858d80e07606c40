#!/usr/bin/python3
"""Checks a .pth written by aubs with PyTorch itself.

    /usr/bin/python3 tools/train/check_torch_load.py MODEL.pth [--same-as REFERENCE.pth] [--input X.f32 ...]

torch.load(MODEL, weights_only=True) must give a state_dict that the paper's GRUNetPack
(model.ipynb: GRU(17, H), Linear(H, 52), Dropout, ReLU) loads with strict=True: the same keys
and shapes. With --same-as, every tensor must equal the reference checkpoint's bit for bit and
both models must give identical outputs on the inputs (T x 17 float32 files, e.g.
tests/data/infer/input_*.f32). Exits 1 with the reason on any difference.

To check the file the C++ test writes:
    AUBS_CHECKPOINT_OUT=/tmp/rewritten.pth build/dev/tests/train/test_checkpoint_writer
    /usr/bin/python3 tools/train/check_torch_load.py /tmp/rewritten.pth \
        --same-as tests/data/infer/gru_h128.pth --input tests/data/infer/input_*.f32
"""
import argparse
import os
import sys

import numpy as np
import torch
from torch.nn.utils.rnn import pack_sequence

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "infer"))
from make_gru_fixtures import GRUNetPack  # noqa: E402  the paper's class, defined once


def load(path):
    state = torch.load(path, weights_only=True)
    hidden = state["gru.weight_hh_l0"].shape[1]
    model = GRUNetPack(state["gru.weight_ih_l0"].shape[1], hidden, state["linear.weight"].shape[0])
    model.load_state_dict(state, strict=True)  # raises on a missing, extra or misshapen key
    model.eval()
    return state, model


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("checkpoint")
    parser.add_argument("--same-as")
    parser.add_argument("--input", nargs="*", default=[])
    args = parser.parse_args()
    state, model = load(args.checkpoint)
    print(f"torch {torch.__version__}: {args.checkpoint} loads with weights_only=True into GRUNetPack (strict)")
    for key, t in state.items():
        print(f"  {key} {tuple(t.shape)} {t.dtype}")
    if not args.same_as:
        return 0
    ref_state, ref_model = load(args.same_as)
    if list(state) != list(ref_state):
        sys.exit(f"keys differ: {list(state)} vs {list(ref_state)}")
    for key in state:
        if not torch.equal(state[key], ref_state[key]):
            sys.exit(f"{key} differs from {args.same_as}")
    print(f"  every tensor equals {args.same_as} bit for bit")
    with torch.no_grad():
        for path in args.input:
            x = torch.from_numpy(np.fromfile(path, dtype=np.float32).reshape(-1, state["gru.weight_ih_l0"].shape[1]))
            if not torch.equal(model(pack_sequence([x])), ref_model(pack_sequence([x]))):
                sys.exit(f"outputs differ on {path}")
        if args.input:
            print(f"  identical outputs on {len(args.input)} inputs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
