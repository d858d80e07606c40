#pragma once
// The dataset panel's background work: find (core/metrics/dataset_sources.h) and pair the files,
// then score the recordings a chunk at a time with core's runMetrics (io's batch loader,
// parallel, one error per file) and hand each chunk to the GUI as soon as it is done, so results
// stream into the table while the rest loads. When an ELAN file `<key>.eaf` lies in the ground-truth folder, the recording is also
// scored per label of each of its interval tiers (issue 8: metrics per label).
//
// Runs with QtConcurrent and a QPromise: each chunk is one result of the QFuture
// (QFutureWatcher::resultReadyAt), progress is the number of recordings done. cancel() stops it
// within one file read: recordings already scored are kept.

#include "core/metrics/evaluation_run.h"
#include "core/metrics/dataset_sources.h"
#include "widgets/metrics/background_job.h"

#include <QHash>
#include <optional>

namespace aubs {

struct LabelMetrics {
    QString tier;
    QString label;
    metrics::RecordingMetrics metrics;  // scored only inside the label's intervals
};

struct DatasetBatch {
    // The first batch: what was found (sources, pairing, the ELAN files by key), or why nothing.
    std::optional<DatasetSources> sources;
    std::optional<metrics::Pairing> pairing;
    QHash<QString, QString> annotationFiles;  // key -> .eaf
    QString fatalError;
    // Every batch: the chunk's results.
    std::vector<metrics::RecordingMetrics> recordings;
    std::vector<LabelMetrics> labels;
    std::vector<metrics::FileFailure> failures;
};

struct DatasetRequest {
    QString folder;          // used when sources is empty: sourcesInFolder(folder)
    DatasetSources sources;
    metrics::MetricOptions options;
    int jobs = 0;            // <= 0: one per core
    int chunk = 32;          // recordings per streamed batch
};

using DatasetJob = BackgroundJob<DatasetBatch>;
DatasetJob startDatasetJob(DatasetRequest request);

}  // namespace aubs
