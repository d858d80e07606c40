#pragma once
// Aggregates of recording metrics over a data set:
// - the paper's mean: each recording counts once (np.mean over the per-recording values);
// - a frame-weighted mean: each recording weighs by its compared frames, so long takes count more;
// - the same per participant, volume and script;
// - a percentile bootstrap confidence interval of the paper's mean: recordings are resampled with
//   replacement (resamples times, std::mt19937_64 seeded with seed, indices drawn with
//   std::uniform_int_distribution), the mean is taken of each resample, and the interval is the
//   (1-level)/2 and (1+level)/2 quantiles of those means (linear interpolation between order
//   statistics, numpy's default). The same seed and input order give the same interval.
// NaN values (undefined metrics) are left out of every mean.

#include "core/metrics/recording_metrics.h"

#include <array>
#include <vector>

namespace aubs::metrics {

enum class Metric { Rmse, Mae, R2, Cosine, Precision, Recall };
constexpr std::array<Metric, 6> kRecordingMetrics = {Metric::Rmse, Metric::Mae, Metric::R2,
                                                     Metric::Cosine, Metric::Precision, Metric::Recall};
QString metricId(Metric m);     // "rmse", "mae", "r2", "cosine", "precision", "recall"
QString metricLabel(Metric m);  // "RMSE", "MAE", "R²", ... (untranslated; views translate)
double metricValue(const Scores &s, Metric m);
void setMetricValue(Scores &s, Metric m, double v);
// True when larger values are better (R2, cosine, precision, recall).
bool higherIsBetter(Metric m);

struct BootstrapOptions {
    int resamples = 2000;  // 0 disables the interval
    quint64 seed = 42;
    double level = 0.95;
};

struct Summary {
    int recordings = 0;
    qint64 frames = 0;
    Scores mean;           // the paper's mean
    Scores frameWeighted;
    Scores ciLow, ciHigh;  // bootstrap interval of the paper's mean (NaN when disabled)
};

struct GroupSummary {
    QString by;     // "participant", "volume", "script"
    QString value;  // e.g. "high"
    Summary summary;
};

struct SetSummary {
    QString predictionSet;
    Summary all;
    std::vector<GroupSummary> groups;
};

// Per prediction set and label (RecordingMetrics::labels): the paper's mean over the recordings
// that have frames of that label, and their frames. Sets in order of appearance, labels sorted.
struct LabelSummary {
    QString predictionSet;
    QString label;
    int recordings = 0;
    qint64 frames = 0;
    Scores mean;
};
std::vector<LabelSummary> summariseByLabel(const std::vector<RecordingMetrics> &rows);

Summary summarise(const std::vector<const RecordingMetrics *> &rows, const BootstrapOptions &bootstrap);
// Per blend shape, the mean over rows (the paper's way: each recording once, NaN left out) of the
// per-shape scores; shapes in the order of the first row that has them.
std::vector<ChannelScores> meanChannelScores(const std::vector<const RecordingMetrics *> &rows);

// One summary per prediction set, in the order sets first appear in rows.
std::vector<SetSummary> summariseBySet(const std::vector<RecordingMetrics> &rows, const BootstrapOptions &bootstrap);

}  // namespace aubs::metrics
