#include "core/train/adam.h"

#include <cmath>
#include <stdexcept>

namespace aubs::train {

AdamOptimizer::AdamOptimizer(AdamOptions options, const infer::GruWeights &parameters)
    : m_options(options), m_m(zeroLike(parameters)), m_v(zeroLike(parameters))
{
}

void AdamOptimizer::step(infer::GruWeights &parameters, const GruGradients &gradients, double lr)
{
    auto same = [](const auto &a, const auto &b, const auto &c) {
        return a.rows() == b.rows() && a.cols() == b.cols() && a.rows() == c.rows() && a.cols() == c.cols();
    };
    if (!same(parameters.weightIh, gradients.weightIh, m_m.weightIh) || !same(parameters.weightHh, gradients.weightHh, m_m.weightHh) ||
        !same(parameters.biasIh, gradients.biasIh, m_m.biasIh) || !same(parameters.biasHh, gradients.biasHh, m_m.biasHh) ||
        !same(parameters.linearWeight, gradients.linearWeight, m_m.linearWeight) ||
        !same(parameters.linearBias, gradients.linearBias, m_m.linearBias))
        throw std::invalid_argument("Adam: parameters, gradients and moments differ in shape");
    ++m_steps;
    const double t = double(m_steps);
    const double stepSize = lr / (1.0 - std::pow(m_options.beta1, t));
    const double correction2Sqrt = std::sqrt(1.0 - std::pow(m_options.beta2, t));
    // PyTorch applies the Python scalars to float32 tensors as float32.
    const float beta1 = float(m_options.beta1), beta2 = float(m_options.beta2);
    const float oneMinusBeta1 = float(1.0 - m_options.beta1), oneMinusBeta2 = float(1.0 - m_options.beta2);
    const float decay = float(m_options.weightDecay), eps = float(m_options.eps);
    const float correction = float(correction2Sqrt), negStep = float(-stepSize);
    auto update = [&](auto &param, auto &m, auto &v, const auto &grad) {
        for (Eigen::Index j = 0; j < param.size(); ++j) {
            float g = grad.data()[j];
            if (decay != 0)
                g = g + decay * param.data()[j];
            float &mj = m.data()[j], &vj = v.data()[j];
            mj = mj * beta1 + oneMinusBeta1 * g;
            vj = vj * beta2 + oneMinusBeta2 * g * g;
            const float denom = std::sqrt(vj) / correction + eps;
            param.data()[j] += negStep * (mj / denom);
        }
    };
    update(parameters.weightIh, m_m.weightIh, m_v.weightIh, gradients.weightIh);
    update(parameters.weightHh, m_m.weightHh, m_v.weightHh, gradients.weightHh);
    update(parameters.biasIh, m_m.biasIh, m_v.biasIh, gradients.biasIh);
    update(parameters.biasHh, m_m.biasHh, m_v.biasHh, gradients.biasHh);
    update(parameters.linearWeight, m_m.linearWeight, m_v.linearWeight, gradients.linearWeight);
    update(parameters.linearBias, m_m.linearBias, m_v.linearBias, gradients.linearBias);
}

}  // namespace aubs::train
