#!/usr/bin/python3
"""PyTorch side of bench/infer (run by bench_infer, which prints the comparison table).

Reads the sequences bench_infer wrote (inputs.f32: all frames, 17 float32 each, lengths.txt),
builds a random-weight GRUNetPack of the given hidden size, saves it with torch.save for the
C++ side to load (so both run the same weights), and times the paper's inference path
(pack_padded_sequence over length-sorted batches, GRU, pad_packed_sequence, Linear, ReLU) for
several batch sizes, and one streaming step (a length-1 sequence with the hidden state carried).
Prints one JSON object on stdout; writes recording 0's output for a parity check.
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import torch
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence, pad_sequence

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from blas_info import blas_info  # noqa: E402  (tools/blas_info.py)


class GRUNetPack(torch.nn.Module):
    def __init__(self, hidden):
        super().__init__()
        self.dropout = torch.nn.Dropout(0.1)
        self.gru = torch.nn.GRU(17, hidden)
        self.linear = torch.nn.Linear(hidden, 52)
        self.relu = torch.nn.ReLU()

    def forward(self, packed):
        out, _ = self.gru(packed)
        padded, _ = pad_packed_sequence(out)
        return self.relu(self.dropout(self.linear(padded)))


def run_batches(model, seqs, batch_size):
    outputs = [None] * len(seqs)
    for start in range(0, len(seqs), batch_size):
        idx = list(range(start, min(start + batch_size, len(seqs))))
        idx.sort(key=lambda i: -len(seqs[i]))
        batch = pad_sequence([seqs[i] for i in idx])
        y = model(pack_padded_sequence(batch, [len(seqs[i]) for i in idx]))
        for slot, i in enumerate(idx):
            outputs[i] = y[: len(seqs[i]), slot]
    return outputs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True)
    ap.add_argument("--hidden", type=int, default=256)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--batch-sizes", default="4,8,16,64,256,750")  # 8: the paper's
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(7)

    lengths = [int(x) for x in open(os.path.join(args.dir, "lengths.txt")).read().split()]
    frames = np.fromfile(os.path.join(args.dir, "inputs.f32"), dtype="<f4").reshape(-1, 17)
    seqs, offset = [], 0
    for n in lengths:
        seqs.append(torch.from_numpy(frames[offset : offset + n].copy()))
        offset += n

    model = GRUNetPack(args.hidden).eval()
    torch.save(model.state_dict(), os.path.join(args.dir, "model.pth"))
    result = {"torch": torch.__version__, "threads": args.threads, "batches": {}}
    with torch.no_grad():
        for bs in [int(b) for b in args.batch_sizes.split(",")]:
            start = time.perf_counter()
            outputs = run_batches(model, seqs, bs)
            result["batches"][str(bs)] = time.perf_counter() - start
        outputs[0].numpy().astype("<f4").tofile(os.path.join(args.dir, "torch_output_0.f32"))

        x = seqs[0][:1].unsqueeze(1)  # (1, 1, 17)
        h = torch.zeros(1, 1, args.hidden)
        steps = 2000
        for _ in range(100):
            y, h = model.gru(x, h)
        start = time.perf_counter()
        for _ in range(steps):
            y, h = model.gru(x, h)
            out = model.relu(model.linear(y))
        result["stream_step_us"] = (time.perf_counter() - start) / steps * 1e6
    result["blas"] = blas_info()
    print(json.dumps(result))


if __name__ == "__main__":
    main()
