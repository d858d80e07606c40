#include "core/metrics/recording_metrics.h"

namespace aubs::metrics {

RecordingMetrics evaluate(const AlignedPair &a, const MetricOptions &options)
{
    RecordingMetrics m;
    m.frames = a.frames();
    m.groundTruthFrames = a.groundTruthFrames;
    m.predictionFrames = a.predictionFrames;
    m.droppedInvalid = a.droppedInvalid;
    RecordingScores scores = scoreRecording(a.groundTruth, a.prediction, a.channels, options.activation);
    m.overall = scores.overall;
    m.channels = std::move(scores.channels);
    m.missingChannels = a.missingInGroundTruth + a.missingInPrediction;
    m.missingChannels.removeDuplicates();
    return m;
}

RecordingMetrics evaluate(const Track &groundTruth, const Track &prediction, const MetricOptions &options)
{
    RecordingMetrics m = evaluate(align(groundTruth, prediction, options.align), options);
    m.groundTruthPath = groundTruth.source().path;
    m.predictionPath = prediction.source().path;
    return m;
}

}  // namespace aubs::metrics
