#pragma once
// The studio's current recording as a metrics request: every prediction track against the ground
// truth, as the session holds them (a rate override re-times the track in memory), each prediction
// with its own offset relative to the ground truth, optionally only inside annotation windows. The
// one place the session becomes numbers: the metrics panel and File > Export report both build the
// request here and run it through core's runMetrics (core/metrics/metrics_run.h), so they agree.
// The request holds the session's shared, immutable tracks, so it is built on the GUI thread and
// run on a worker thread.

#include "core/metrics/metrics_run.h"

#include <optional>

namespace aubs {

class Session;

// Which annotations restrict the metrics: a tier, or one label of it; inside or outside them.
struct AnnotationRestriction {
    QString tier;   // empty: no restriction
    QString label;  // empty: every annotation of the tier
    bool exclude = false;
};

// The chosen annotations as the metrics panel lists them: "TIER" or "TIER: LABEL".
QString selectionName(const AnnotationRestriction &restriction);

// Returns nullopt with *why when there is nothing to compare (no ground truth, no prediction), the
// restriction names an unknown tier, or it leaves no time to score. Prediction names are made
// unique ("GRU", "GRU (2)"): they name the prediction sets.
std::optional<metrics::MetricsRequest> sessionRequest(const Session &session, const metrics::MetricOptions &options,
                                                      const AnnotationRestriction &restriction, QString *why);

struct RecordingEvaluation {
    std::vector<metrics::RecordingMetrics> results;  // one per prediction that could be compared
    QStringList problems;                            // one line per prediction that could not
};

// runMetrics on one thread, without bootstrap intervals (the panel shows none). Never throws.
RecordingEvaluation evaluateRecording(const metrics::MetricsRequest &request);

}  // namespace aubs
