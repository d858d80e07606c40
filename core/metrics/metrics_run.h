#pragma once
// One metrics run from file paths to the written result: pair the files, keep this shard's
// recordings, evaluate them, and summarise per prediction set. The command line, the report and
// the dataset panel all go through here.

#include "core/metrics/metrics_result.h"

#include <functional>
#include <optional>

namespace aubs::metrics {

struct MetricsRequest {
    PairingInput pairing;
    // Instead of pairing files: recordings given directly, e.g. the studio's current recording
    // with its tracks in memory and per-prediction offsets (PairedRecording's optional fields).
    std::optional<Pairing> paired;
    MetricOptions options;
    BootstrapOptions bootstrap;
    // Optional: sets a recording's windows (PairedRecording::restrictToWindows, labelWindows)
    // before it is scored, e.g. annotationWindows() of core/annotation/recording_windows.h. A
    // FileError it throws becomes that recording's failure.
    std::function<void(PairedRecording &)> attachWindows;
};

struct MetricsRun {
    MetricsResult result;
    std::vector<SetSummary> summaries;
    std::vector<LabelSummary> labels;  // when labelWindows were attached
};

// Shard K of N (1-based) takes the recordings i with i % N == K - 1 of the sorted pairing; the
// unpaired-file report is the same in every shard. Throws FileError for a missing path.
MetricsRun runMetrics(const MetricsRequest &request, const RunControl &control, int shardIndex = 1, int shardCount = 1);

}  // namespace aubs::metrics
