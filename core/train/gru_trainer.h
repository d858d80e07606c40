#pragma once
// Backpropagation through time for GRUNetPack (core/infer/gru_network.h has the forward and the
// gate equations): GRU I -> H, Linear H -> O, Dropout, ReLU, on variable-length sequences that
// are each independent, as PyTorch's packed sequences are (h_0 = 0 for each, no padding).
//
// Losses are PyTorch's, per sequence over its unpadded T x O values, and SUMMED over the
// sequences of a batch as the paper's code does (its batch loss is the sum of per-sequence
// losses):
//   L1   = mean |y - t|
//   MSE  = mean (y - t)^2
//   RMSE = sqrt(MSE + 1e-7)
// Everything is float32 like PyTorch's CPU training; the loss value is accumulated in double.
// docs/training.md has the derivation, the parity with PyTorch and the speed.

#include "core/infer/gru_network.h"

#include <QtGlobal>
#include <memory>
#include <vector>

namespace aubs::train {

// One training pair: inputs 17 x T (AU intensities / 5) and targets 52 x T (blend shapes),
// features x frames as core/infer/network.h. T >= 1, the same T for both.
struct TrainingSequence {
    infer::FrameMatrix input;
    infer::FrameMatrix target;
};

enum class Loss { L1, Mse, Rmse };

// The paper's initialisation: every parameter (weights and biases) drawn from N(0, stddev^2),
// reproducibly from seed (our own Box-Muller on mt19937_64, the same on every platform).
infer::GruWeights initialWeights(int inputs, int hidden, int outputs, double stddev, quint64 seed);

// Throws std::invalid_argument when w is not a consistent GRUNetPack (the shapes of
// infer::GruNetwork's constructor) with inputs x and outputs y.
void checkWeights(const infer::GruWeights &w, int inputs, int outputs);

// Dropout of the linear layer's outputs (before the ReLU, as GRUNetPack orders them): each value
// kept with probability 1 - p and then scaled by 1 / (1 - p), else zeroed (PyTorch's
// nn.Dropout in training mode). The mask of sequence `index` in a batch depends only on
// (seed, index): the same whatever the thread count.
struct DropoutDraw {
    double p = 0;
    quint64 seed = 0;
};

// The gradients of the summed batch loss with respect to each parameter, in the layout of the
// weights themselves (the same shapes).
using GruGradients = infer::GruWeights;

// Zero tensors of w's shapes.
GruGradients zeroLike(const infer::GruWeights &w);

// Forward and backward of one batch. Keeps W_hh packed for the recurrent steps; its buffers
// are reused from batch to batch (one per thread), nothing grows with the data set.
class GruTrainer {
public:
    GruTrainer();
    ~GruTrainer();
    GruTrainer(GruTrainer &&) noexcept;
    GruTrainer &operator=(GruTrainer &&) noexcept;

    // The summed loss of batch and, into gradients (resized and overwritten), its gradient.
    // dropout.p == 0: no dropout. Sequences are processed sorted by length, split over up to
    // threads threads; the result is bit-identical for the same inputs and thread count.
    double lossAndGradients(const infer::GruWeights &w, const std::vector<const TrainingSequence *> &batch, Loss loss,
                            DropoutDraw dropout, int threads, GruGradients &gradients);

    // The summed loss without gradients (evaluation: dropout off).
    double loss(const infer::GruWeights &w, const std::vector<const TrainingSequence *> &batch, Loss loss, int threads);

    // Outputs (O x T) of the network in evaluation mode: equal to infer::GruNetwork's predictions.
    std::vector<infer::FrameMatrix> predict(const infer::GruWeights &w, const std::vector<const TrainingSequence *> &batch,
                                            int threads);

    // The dropout mask the trainer applies to sequence `index` of a batch of this draw (O x T,
    // values 0 or 1 / (1 - p)): exposed so that tests can check the rate and the scaling.
    static infer::FrameMatrix dropoutMask(DropoutDraw dropout, int index, int outputs, int frames);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// The per-sequence loss of prediction y against target t (both O x T), the paper's definition.
double sequenceLoss(Loss loss, const infer::FrameMatrix &y, const infer::FrameMatrix &t);

}  // namespace aubs::train
