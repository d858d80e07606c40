#!/usr/bin/python3
"""Makes the PyTorch parity fixtures of tests/train (committed in tests/data/train/).

Run with Debian's python3-torch (1.13):  /usr/bin/python3 tools/train/make_training_fixtures.py

The paper's GRUNetPack (GRU 17 -> H, Linear H -> 52, Dropout, ReLU) trained as the paper's code
trains it: packed sequences sorted by length, the loss of each sequence over its unpadded values
summed over the batch, torch.optim.Adam, a scheduler stepped once per epoch. Dropout off (p = 0),
one thread. Writes, all small (H = 16):
- seq_<i>_input.f32 (T x 17) and seq_<i>_target.f32 (T x 52): sequences of different lengths,
  float32 row-major;
- initial.f32: the initial parameters, the six tensors of the state_dict in its order
  (gru.weight_ih_l0, weight_hh_l0, bias_ih_l0, bias_hh_l0, linear.weight, linear.bias), each
  row-major, concatenated;
- grad_<loss>.f32: the gradients of every parameter after one batch of all sequences, same layout;
- initial_h13.f32, grad_h13_rmse.f32: the same for H = 13, not a multiple of the kernels' lanes;
- adam_<case>.f32: the parameters after `epochs` epochs of the given batches (Adam steps);
- fixtures.json: the index (lengths, batches, schedules, PyTorch's learning rate per epoch).
"""
import json
import os

import numpy as np
import torch
from torch.nn.utils.rnn import pack_padded_sequence, pad_packed_sequence, pad_sequence

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data", "train")
HIDDEN = 16
LENGTHS = [23, 5, 17, 1, 9]

torch.manual_seed(20261222)
torch.set_num_threads(1)


class GRUNetPack(torch.nn.Module):
    """The paper's GRUNetPack (model.ipynb)."""

    def __init__(self, input_size=17, hidden_size=HIDDEN, output_size=52, dropout_p=0.0):
        super().__init__()
        self.dropout = torch.nn.Dropout(dropout_p)
        self.gru = torch.nn.GRU(input_size, hidden_size)
        self.linear = torch.nn.Linear(hidden_size, output_size)
        self.relu = torch.nn.ReLU()

    def forward(self, packed):
        out, _ = self.gru(packed)
        padded, _ = pad_packed_sequence(out)
        return self.relu(self.dropout(self.linear(padded)))


def per_sequence_loss(name, y, t):
    if name == "l1":
        return torch.nn.functional.l1_loss(y, t)
    mse = torch.nn.functional.mse_loss(y, t)
    return mse if name == "mse" else torch.sqrt(mse + 1e-7)


def batch_loss(model, inputs, targets, indices, loss):
    """The paper's batch loss: packed forward, then the sum of the per-sequence losses."""
    order = sorted(indices, key=lambda i: -len(inputs[i]))
    packed = pack_padded_sequence(pad_sequence([inputs[i] for i in order]), [len(inputs[i]) for i in order])
    y = model(packed)
    total = 0
    for slot, i in enumerate(order):
        total = total + per_sequence_loss(loss, y[: len(inputs[i]), slot], targets[i])
    return total


def flat(tensors):
    return np.concatenate([t.detach().numpy().astype("<f4").ravel() for t in tensors])


def write_f32(name, array):
    np.ascontiguousarray(array, dtype="<f4").tofile(os.path.join(OUT, name))


def scheduler_for(kind, optimizer):
    if kind["kind"] == "step":
        return torch.optim.lr_scheduler.StepLR(optimizer, kind["stepSize"], kind["gamma"])
    if kind["kind"] == "multistep":
        return torch.optim.lr_scheduler.MultiStepLR(optimizer, kind["milestones"], kind["gamma"])
    if kind["kind"] == "cosine":
        return torch.optim.lr_scheduler.CosineAnnealingLR(optimizer, kind["tMax"], kind["etaMin"])
    return None


def rates(kind, base, epochs):
    """PyTorch's learning rate in each epoch, the scheduler stepped after each."""
    p = torch.nn.Parameter(torch.zeros(1))
    opt = torch.optim.Adam([p], lr=base)
    sched = scheduler_for(kind, opt)
    out = []
    for _ in range(epochs):
        out.append(opt.param_groups[0]["lr"])
        opt.step()
        if sched:
            sched.step()
    return out


def main():
    os.makedirs(OUT, exist_ok=True)
    inputs = [torch.rand(n, 17) for n in LENGTHS]
    # Targets with exact zeros (ReLU outputs are often 0) and values above the outputs.
    targets = [torch.clamp(torch.rand(n, 52) * 0.6 - 0.1, min=0.0) for n in LENGTHS]
    sequences = []
    for i, (x, t) in enumerate(zip(inputs, targets)):
        write_f32(f"seq_{i}_input.f32", x.numpy())
        write_f32(f"seq_{i}_target.f32", t.numpy())
        sequences.append({"input": f"seq_{i}_input.f32", "target": f"seq_{i}_target.f32", "frames": len(x)})

    model = GRUNetPack()
    # Larger than the paper's N(0, 0.01) so that every gate works away from its linear range.
    with torch.no_grad():
        for p in model.parameters():
            p.normal_(0.0, 0.3)
    initial = {k: v.clone() for k, v in model.state_dict().items()}
    write_f32("initial.f32", flat(model.parameters()))

    everyone = list(range(len(LENGTHS)))
    gradients = {}
    for loss in ("l1", "mse", "rmse"):
        model.load_state_dict(initial)
        model.zero_grad()
        value = batch_loss(model, inputs, targets, everyone, loss)
        value.backward()
        write_f32(f"grad_{loss}.f32", flat(p.grad for p in model.parameters()))
        gradients[loss] = {"file": f"grad_{loss}.f32", "loss": value.item()}

    # L1 is checked on one batch only: its gradient jumps by 1/n where an output crosses its
    # target or the ReLU's zero, so float32 rounding can flip it and Adam then amplifies the flip.
    batches = [[0, 3], [4, 1, 2]]
    epochs = 6
    cases = [
        {"name": "none", "schedule": {"kind": "none"}, "loss": "rmse", "lr": 1e-2, "weightDecay": 0.0},
        {"name": "step", "schedule": {"kind": "step", "stepSize": 2, "gamma": 0.5}, "loss": "mse", "lr": 1e-2,
         "weightDecay": 0.0},
        {"name": "multistep", "schedule": {"kind": "multistep", "milestones": [1, 3, 4], "gamma": 0.3}, "loss": "mse",
         "lr": 1e-2, "weightDecay": 0.0},
        {"name": "cosine", "schedule": {"kind": "cosine", "tMax": 4, "etaMin": 1e-4}, "loss": "rmse", "lr": 1e-2,
         "weightDecay": 0.0},
        {"name": "decay", "schedule": {"kind": "none"}, "loss": "rmse", "lr": 1e-2, "weightDecay": 0.05},
    ]
    for case in cases:
        model.load_state_dict(initial)
        opt = torch.optim.Adam(model.parameters(), lr=case["lr"], weight_decay=case["weightDecay"])
        sched = scheduler_for(case["schedule"], opt)
        for _ in range(epochs):
            for b in batches:
                opt.zero_grad()
                batch_loss(model, inputs, targets, b, case["loss"]).backward()
                opt.step()
            if sched:
                sched.step()
        case["file"] = f"adam_{case['name']}.f32"
        write_f32(case["file"], flat(model.parameters()))

    schedules = []
    for kind in ({"kind": "step", "stepSize": 7, "gamma": 0.1}, {"kind": "step", "stepSize": 1, "gamma": 0.9},
                 {"kind": "multistep", "milestones": [3, 10, 10, 25], "gamma": 0.5},
                 {"kind": "cosine", "tMax": 10, "etaMin": 0.0}, {"kind": "cosine", "tMax": 7, "etaMin": 1e-5}):
        schedules.append({"schedule": kind, "base": 1e-3, "rates": rates(kind, 1e-3, 40)})

    # A hidden size that is not a multiple of the kernels' 8 lanes (padded units must stay inert).
    odd = GRUNetPack(hidden_size=13)
    with torch.no_grad():
        for p in odd.parameters():
            p.normal_(0.0, 0.3)
    write_f32("initial_h13.f32", flat(odd.parameters()))
    odd.zero_grad()
    batch_loss(odd, inputs, targets, everyone, "rmse").backward()
    write_f32("grad_h13_rmse.f32", flat(p.grad for p in odd.parameters()))

    index = {"torch": torch.__version__, "hidden": HIDDEN, "inputs": 17, "outputs": 52, "sequences": sequences,
             "initial": "initial.f32", "gradients": gradients, "batches": batches, "epochs": epochs,
             "adam": cases, "schedules": schedules}
    with open(os.path.join(OUT, "fixtures.json"), "w") as f:
        json.dump(index, f, indent=1)


if __name__ == "__main__":
    main()
