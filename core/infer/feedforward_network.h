#pragma once
// Frame-by-frame networks: a chain of affine layers then an output activation, each frame
// independent of the others. Two models are this:
// - FCNet of the paper's code: linear1 (I -> H), linear2 (H -> H), out (H -> O), then ReLU. The
//   code (model.ipynb, class FCNet) applies no activation between the layers; we keep that.
// - the FACS-to-ARKit baseline (resources/models/facs_to_arkit_baseline.json): one affine layer, output clamped to [0, 1].

#include "core/infer/network.h"

namespace aubs::infer {

struct AffineLayer {
    Eigen::MatrixXf weight;  // outputs x inputs (PyTorch's Linear.weight)
    Eigen::VectorXf bias;    // outputs
};

enum class OutputActivation { None, Relu, Clamp01 };

class FeedForwardNetwork final : public Network {
public:
    // Throws std::invalid_argument when consecutive layers do not fit.
    FeedForwardNetwork(QString architecture, std::vector<AffineLayer> layers, OutputActivation activation);

    QString architecture() const override { return m_architecture; }
    int inputSize() const override { return int(m_layers.front().weight.cols()); }
    int outputSize() const override { return int(m_layers.back().weight.rows()); }
    std::vector<FrameMatrix> predict(const std::vector<const FrameMatrix *> &sequences, int threads) const override;
    std::unique_ptr<StreamingPredictor> stream() const override;

    const std::vector<AffineLayer> &layers() const { return m_layers; }
    FrameMatrix forward(const FrameMatrix &input) const;

private:
    QString m_architecture;
    std::vector<AffineLayer> m_layers;
    OutputActivation m_activation;
};

}  // namespace aubs::infer
