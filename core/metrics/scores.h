#pragma once
// The metrics of one comparison of ground truth and prediction, computed in double on samples that
// are already paired frame by frame (see alignment.h).
//
// Recording-level values pool every (frame, blend shape) value into one flattened vector, exactly
// as the paper's code does on its T x 52 tensors:
//   rmse      = sqrt(mean((p - t)^2) + 1e-7)          (the paper's RMSELoss, epsilon included)
//   mae       = mean(|p - t|)
//   r2        = 1 - sum((t - p)^2) / sum((t - mean(t))^2)   (torchmetrics R2Score on the flat vector)
//   cosine    = <p, t> / (|p| |t|)
//   precision = #(p active and t active) / #(p active)
//   recall    = #(p active and t active) / #(t active)
// "Active" is the paper's "not exactly zero" when the threshold is 0 (ReLU outputs and the
// preprocessed ground truth hold exact zeros), and "greater than the threshold" otherwise, for
// sources without exact zeros (EmoTalk, MediaPipe).
//
// Undefined values are NaN (written as null / empty), with one exception kept for fidelity: the
// recording-level precision and recall are 0 when nothing is active, as the paper's code returns.
// Per blend shape there is no paper definition, so an undefined precision, recall, R2 or Pearson
// correlation (e.g. a shape that is zero throughout) stays NaN rather than reading as a failure.

#include <Eigen/Core>
#include <QString>
#include <QStringList>
#include <vector>

namespace aubs::metrics {

// Added to the mean squared error before the square root, as the paper's RMSELoss does.
constexpr double kPaperRmseEpsilon = 1e-7;

struct Scores {
    double rmse = 0;
    double mae = 0;
    double r2 = 0;
    double cosine = 0;
    double pearson = 0;  // per blend shape only; NaN at recording level (not a paper metric)
    double precision = 0;
    double recall = 0;
    qint64 values = 0;  // number of values pooled (frames x shapes, or frames for one shape)
};

struct ChannelScores {
    QString name;  // canonical blend-shape name
    Scores scores;
};

// Activation: exact non-zero when threshold == 0 (the paper), value > threshold otherwise.
struct ActivationRule {
    double threshold = 0.0;
    bool isActive(double v) const { return threshold > 0 ? v > threshold : v != 0.0; }
};

// gt and pred are frames x channels, same shape.
Scores pooledScores(const Eigen::MatrixXd &gt, const Eigen::MatrixXd &pred, const ActivationRule &rule);
// One entry per column, named by names.
std::vector<ChannelScores> channelScores(const Eigen::MatrixXd &gt, const Eigen::MatrixXd &pred,
                                         const QStringList &names, const ActivationRule &rule);

struct RecordingScores {
    Scores overall;                       // as pooledScores
    std::vector<ChannelScores> channels;  // as channelScores
};
// Both at once, with one pass pair over the data (evaluate's path).
RecordingScores scoreRecording(const Eigen::MatrixXd &gt, const Eigen::MatrixXd &pred, const QStringList &names,
                               const ActivationRule &rule);

}  // namespace aubs::metrics
