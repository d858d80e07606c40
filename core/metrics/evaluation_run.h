#pragma once
// Computes the metrics of many paired recordings: loads the files with io's batch loader
// (aubs::loadTracks: parallel, per-file errors) a chunk of recordings at a time, aligns and scores
// each pair on the same number of threads, and collects per-file errors instead of stopping at
// the first bad file. Used by `aubs metrics`, `aubs report` and the dataset panel.

#include "core/metrics/pairing.h"
#include "core/metrics/recording_metrics.h"

#include <atomic>
#include <functional>

namespace aubs::metrics {

struct FileFailure {
    QString path;
    QString message;  // the FileError's one-line form, or what went wrong comparing the pair
};

struct RunResult {
    std::vector<RecordingMetrics> recordings;  // sorted by key, then set order
    std::vector<FileFailure> failures;
    bool cancelled = false;
};

struct RunControl {
    int jobs = 1;
    // Called on the calling thread after each recording, in order.
    std::function<void(int done, int total, const QString &key)> progress;
    const std::atomic_bool *cancel = nullptr;  // set to stop early; finished recordings are kept
    bool keepChannels = true;                  // per-blend-shape scores (off saves memory on huge sets)
};

// Recordings that hold their tracks in memory (PairedRecording::groundTruthTrack, ...) are scored
// from those and their files are not read.
RunResult evaluatePairs(const std::vector<PairedRecording> &recordings, const QStringList &predictionSets,
                        const MetricOptions &options, const RunControl &control);

// The options prediction set `set` of r is scored with: r's windows replace the intervals when it
// restricts to them, and r's offset for that prediction is added. The one place a recording's own
// settings enter the comparison (evaluatePairs and the report's curves use it).
MetricOptions optionsFor(const PairedRecording &r, int set, const MetricOptions &options);

// r's tracks as a run compares them: those held in memory, else read from the files. Throws FileError.
std::shared_ptr<const Track> groundTruthOf(const PairedRecording &r);
std::shared_ptr<const Track> predictionOf(const PairedRecording &r, int set);

}  // namespace aubs::metrics
