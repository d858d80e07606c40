#pragma once
// Adam exactly as PyTorch's torch.optim.Adam (amsgrad off, single-tensor CPU path) updates:
//   g  = grad + weightDecay * p            (L2 added to the gradient, not AdamW)
//   m  = m + (1 - beta1) * (g - m)          (m.lerp_(g, 1 - beta1))
//   v  = beta2 * v + (1 - beta2) * g * g
//   p -= lr / (1 - beta1^t) * m / (sqrt(v) / sqrt(1 - beta2^t) + eps)
// with t the step count from 1; scalars in double, tensors in float32 as PyTorch computes them.

#include "core/train/gru_trainer.h"

namespace aubs::train {

struct AdamOptions {
    double learningRate = 1e-3, beta1 = 0.9, beta2 = 0.999, eps = 1e-8, weightDecay = 0;
};

class AdamOptimizer {
public:
    AdamOptimizer() = default;
    // Moments start at zero in the shapes of parameters.
    AdamOptimizer(AdamOptions options, const infer::GruWeights &parameters);

    // One step with learning rate lr (the schedule's rate for the current epoch). Throws
    // std::invalid_argument when gradients or the moments have other shapes than parameters.
    void step(infer::GruWeights &parameters, const GruGradients &gradients, double lr);

    const AdamOptions &options() const { return m_options; }
    qint64 steps() const { return m_steps; }
    // The moments, for the training state (saved and restored bit for bit).
    infer::GruWeights &firstMoment() { return m_m; }
    infer::GruWeights &secondMoment() { return m_v; }
    const infer::GruWeights &firstMoment() const { return m_m; }
    const infer::GruWeights &secondMoment() const { return m_v; }
    void setSteps(qint64 steps) { m_steps = steps; }

private:
    AdamOptions m_options;
    infer::GruWeights m_m, m_v;
    qint64 m_steps = 0;
};

}  // namespace aubs::train
