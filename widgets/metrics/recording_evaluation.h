#pragma once
// The metrics of the studio's current recording: every prediction track against the ground truth,
// on the clock (each track's offset applied) and optionally only inside annotation windows.
// Inputs are plain values holding the session's shared, immutable tracks, so the metrics panel
// builds them on the GUI thread and scores them on a worker thread.

#include "core/annotation/intervals.h"
#include "core/metrics/recording_metrics.h"

#include <memory>
#include <optional>

namespace aubs {

class Session;

struct RecordingEvaluationInput {
    struct Source {
        QString name;
        std::shared_ptr<const Track> track;
        double offsetSeconds = 0;
    };
    Source groundTruth;
    std::vector<Source> predictions;
    metrics::MetricOptions options;
    // Clock-time windows to score inside; nullopt: the whole recording.
    std::optional<annotation::IntervalList> windows;
};

struct RecordingEvaluation {
    std::vector<metrics::RecordingMetrics> results;  // one per prediction that could be compared
    QStringList problems;                            // one line per prediction that could not
};

// Which annotations restrict the metrics: a tier, or one label of it; inside or outside them.
struct AnnotationRestriction {
    QString tier;   // empty: no restriction
    QString label;  // empty: every annotation of the tier
    bool exclude = false;
};

// The chosen annotations as the metrics panel lists them: "TIER" or "TIER: LABEL".
QString selectionName(const AnnotationRestriction &restriction);

// The session's ground truth (the first track of that role) and its prediction tracks. Returns
// nullopt with *why when there is nothing to compare. The windows come from the session's
// annotations; an unknown tier gives *why too.
std::optional<RecordingEvaluationInput> evaluationInput(const Session &session, const metrics::MetricOptions &options,
                                                        const AnnotationRestriction &restriction, QString *why);

// The input's windows on the ground truth's own clock (clock time minus its offset), as
// core/metrics takes them. Empty when the windows leave no time to score.
std::vector<metrics::Interval> groundTruthIntervals(const RecordingEvaluationInput &input);

// Never throws: a prediction that shares no channel with the ground truth becomes a problem line.
RecordingEvaluation evaluateRecording(const RecordingEvaluationInput &input);

}  // namespace aubs
