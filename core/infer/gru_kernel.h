#pragma once
// The GRU recurrence h_t = GRU(x_t, h_{t-1}), the one hot loop of inference.
//
// Why hand-written and not Eigen: aubs_core is compiled for baseline x86-64 (SSE2), and a
// per-step Eigen product re-packs the 3H x H recurrent matrix on every call. This kernel keeps
// W_hh packed once in the order the loop reads it, fuses the gate nonlinearities into the
// product (no intermediate 3H vector), advances up to kTile recordings per pass over the
// weights, and is compiled twice with GCC's target_clones (x86-64-v3 = AVX2+FMA, and the
// baseline) so one binary uses AVX2 where the CPU has it and still runs everywhere else.

#include <Eigen/Core>
#include <vector>

namespace aubs::infer {

constexpr int kGruLanes = 8;  // hidden units per block: one 256-bit vector of floats
constexpr int kGruTile = 4;   // recordings advanced together by one pass over W_hh

// Float storage aligned for vector loads.
struct AlignedFloats {
    std::vector<float, Eigen::aligned_allocator<float>> data;
};

// W_hh (3H x H, PyTorch gate order r, z, n) repacked for gruStep: hidden units in blocks of
// kGruLanes; for block q and hidden input k the 3 * kGruLanes floats
// W_r[8q..8q+7][k], W_z[8q..8q+7][k], W_n[8q..8q+7][k]. H is padded to a multiple of
// kGruLanes with zero rows and columns, which keep padded hidden units at exactly 0.
struct PackedRecurrentWeights {
    int hidden = 0;        // H of the checkpoint
    int paddedHidden = 0;  // H rounded up to a multiple of kGruLanes
    AlignedFloats weights;
    AlignedFloats hiddenBiasN;  // b_hn, paddedHidden floats (b_hr and b_hz are folded into the input gates)
};

PackedRecurrentWeights packRecurrentWeights(const Eigen::MatrixXf &weightHh, const Eigen::VectorXf &biasHh);

// One recording's operands for one time step. inputGates holds 3 * paddedHidden floats,
// gate-major (r block, z block, n block): W_ih x_t + b_ih, plus b_hr and b_hz on the r and z
// blocks. previous and next hold paddedHidden floats each and must not overlap. gates, when
// set (training), receives 4 * paddedHidden floats: r, z, n and W_hn h + b_hn, what
// backpropagation needs (core/train).
struct GruStepColumn {
    const float *inputGates;
    const float *previous;
    float *next;
    float *gates = nullptr;
};

// Advances count (1..kGruTile) recordings by one step.
void gruStep(const PackedRecurrentWeights &w, const GruStepColumn *columns, int count);

// Backpropagation through time (core/train). W_hh^T packed for dh_{t-1} = W_hh^T dgh_t: for
// block q of kGruLanes hidden units and row j of the 3P rows of W_hh (gate blocks padded to
// P), the kGruLanes floats W_hh[j][8q..8q+7]; zero for padded rows and units.
struct PackedTransposedRecurrentWeights {
    int hidden = 0;
    int paddedHidden = 0;
    AlignedFloats weights;
};

PackedTransposedRecurrentWeights packRecurrentWeightsTransposed(const Eigen::MatrixXf &weightHh);

// One recording's operands for one step back in time, P = paddedHidden floats per block:
// gates (4P: r, z, n, hn of the forward at t), previous (h_{t-1}), outputGrad (dL/dh_t through
// the output layer), carry (dL/dh_t through h_{t+1}, zero at the last step). Writes
// gateGrad (4P: dL/da_r, dL/da_z, dL/dhn, dL/da_n with a the gate pre-activations and hn =
// W_hn h + b_hn; the first 3P are dL/d(W_hh h + b_hh), rows 0..2P and 3P..4P dL/d(W_ih x + b_ih))
// and carryOut (dL/dh_{t-1}), which must not overlap carry.
struct GruBackwardColumn {
    const float *gates;
    const float *previous;
    const float *outputGrad;
    const float *carry;
    float *gateGrad;
    float *carryOut;
};

// Moves count (1..kGruTile) recordings one step back.
void gruStepBackward(const PackedTransposedRecurrentWeights &w, const GruBackwardColumn *columns, int count);

// C += A B^T for column-major float matrices, C m x n (leading dimension ldc), A m x k (lda),
// B n x k (ldb); m a multiple of kGruLanes. The weight gradients dW = dGates · H^T summed over
// all frames of a sequence. Here and not Eigen because aubs_core is compiled for baseline x86-64,
// where Eigen's product has no AVX2 or FMA; this one has an AVX2 clone.
void accumulateOuterProducts(float *c, int ldc, const float *a, int lda, const float *b, int ldb, int m, int n, int k);

}  // namespace aubs::infer
