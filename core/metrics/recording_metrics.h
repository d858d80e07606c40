#pragma once
// The metrics of one recording for one prediction set: the pooled recording-level scores, the
// per-blend-shape scores, and what was compared (frames, missing channels, files).

#include "core/metrics/alignment.h"
#include "core/metrics/scores.h"
#include "core/model/recording.h"

#include <vector>

namespace aubs::metrics {

struct MetricOptions {
    AlignOptions align;
    ActivationRule activation;
};

// Pooled scores over the frames of one label's windows (PairedRecording::labelWindows).
struct LabelScores {
    QString label;
    int frames = 0;
    Scores scores;
};

struct RecordingMetrics {
    RecordingKey key;
    QString predictionSet;   // name of the prediction set ("GRUNetPack", "EmoTalk")
    QString groundTruthPath;
    QString predictionPath;
    int frames = 0;          // frames compared after alignment and masking
    int groundTruthFrames = 0;
    int predictionFrames = 0;
    int droppedInvalid = 0;
    Scores overall;
    std::vector<ChannelScores> channels;  // empty for rows read back from a CSV or JSON summary
    QStringList missingChannels;          // shapes absent from either file
    std::vector<LabelScores> labels;      // labels with at least one frame, in the windows' order
};

RecordingMetrics evaluate(const Track &groundTruth, const Track &prediction, const MetricOptions &options);
// The same on an already aligned pair (the report reuses the alignment for its plots).
RecordingMetrics evaluate(const AlignedPair &aligned, const MetricOptions &options);

}  // namespace aubs::metrics
