#!/usr/bin/python3
"""PyTorch side of bench/train (run by bench_train, which prints the comparison table).

Reads the training set bench_train wrote (lengths.txt; frames.f32: per sequence its T x 17 inputs
then its T x 52 targets, float32) and times a fraction of one epoch of the paper's training
(GRUNetPack, RMSE = sqrt(MSE + 1e-7) per sequence summed over the batch, Adam lr 1e-3, dropout 0.1,
batches of shuffled sequences) in two forms, extrapolated to the whole epoch:
- padded: the batch padded to its longest sequence through nn.GRU, the loss masked to each
  sequence's length (the same gradients as packing, PyTorch's fastest CPU form);
- packed: pack_padded_sequence as the paper's code runs it.
The packed form is 10-20x slower: it runs without a warm-up batch (its own cost dwarfs the first
call's). Run it with OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset (bench_train does). Prints one JSON object
with both timings, torch's version and which BLAS kernel ran (threadpoolctl).
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import torch
from threadpoolctl import threadpool_info
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence, pad_sequence

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "infer"))
from bench_torch import GRUNetPack  # noqa: E402  the paper's model, as bench/infer uses it


def head(model, out):
    """GRUNetPack's layers after the GRU, in the paper's order."""
    return model.relu(model.dropout(model.linear(out)))


def rmse(y, t):
    return torch.sqrt(torch.nn.functional.mse_loss(y, t) + 1e-7)


def padded_loss(model, xs, ts):
    lengths = torch.tensor([len(x) for x in xs])
    out, _ = model.gru(pad_sequence(xs))
    y = head(model, out)
    t = pad_sequence(ts)
    mask = (torch.arange(y.shape[0])[:, None] < lengths[None, :]).to(y.dtype)[:, :, None]
    mse = (((y - t) ** 2) * mask).sum(dim=(0, 2)) / (lengths.to(y.dtype) * 52)
    return torch.sqrt(mse + 1e-7).sum()


def packed_loss(model, xs, ts):
    packed = pack_padded_sequence(pad_sequence(xs), [len(x) for x in xs])
    out, _ = model.gru(packed)
    y = head(model, pad_packed_sequence(out)[0])
    return sum(rmse(y[: len(x), i], t) for i, (x, t) in enumerate(zip(xs, ts)))


def time_form(loss_fn, xs, ts, hidden, batch, fraction, warm_up):
    torch.manual_seed(0)
    model = GRUNetPack(hidden)
    for p in model.parameters():
        torch.nn.init.normal_(p, 0.0, 0.01)
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    order = np.random.default_rng(0).permutation(len(xs))
    batches = [order[i : i + batch] for i in range(0, len(xs), batch)]
    run = max(1, int(round(fraction * len(batches))))

    def step(b):
        idx = sorted(b, key=lambda i: -len(xs[i]))
        opt.zero_grad()
        loss_fn(model, [xs[i] for i in idx], [ts[i] for i in idx]).backward()
        opt.step()

    if warm_up:
        step(batches[-1])  # not timed
    frames = 0
    c0 = time.process_time()
    t0 = time.perf_counter()
    for b in batches[:run]:
        step(b)
        frames += sum(len(xs[i]) for i in b)
    elapsed = time.perf_counter() - t0
    cpu = time.process_time() - c0
    total = sum(len(x) for x in xs)
    return {"batches": run, "seconds": elapsed, "frames": frames, "epoch_seconds": elapsed * total / frames,
            "epoch_cpu_seconds": cpu * total / frames}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True)
    ap.add_argument("--hidden", type=int, default=256)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--padded-fraction", type=float, default=0.1)
    ap.add_argument("--packed-fraction", type=float, default=0.02)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    lengths = [int(v) for v in open(os.path.join(args.dir, "lengths.txt")).read().split()]
    data = np.fromfile(os.path.join(args.dir, "frames.f32"), dtype="<f4")
    xs, ts, at = [], [], 0
    for n in lengths:
        xs.append(torch.from_numpy(data[at : at + n * 17].reshape(n, 17)))
        at += n * 17
        ts.append(torch.from_numpy(data[at : at + n * 52].reshape(n, 52)))
        at += n * 52
    blas = "; ".join(
        f"{i.get('internal_api')} {i.get('version')} {i.get('architecture', '')} threads {i.get('num_threads')}"
        for i in threadpool_info())
    result = {"torch": torch.__version__, "blas": blas, "threads": torch.get_num_threads()}
    result["padded"] = time_form(padded_loss, xs, ts, args.hidden, args.batch, args.padded_fraction, True)
    print(f"  padded: {result['padded']}", file=sys.stderr)
    if args.packed_fraction > 0:
        result["packed"] = time_form(packed_loss, xs, ts, args.hidden, args.batch, args.packed_fraction, False)
        print(f"  packed: {result['packed']}", file=sys.stderr)
    print(json.dumps(result))


if __name__ == "__main__":
    main()
