#include "widgets/dataset/dataset_job.h"

#include "core/annotation/eaf.h"
#include "core/annotation/intervals.h"
#include "core/annotation/metrics_windows.h"
#include "core/annotation/recording_windows.h"
#include "core/io/file_error.h"
#include "core/io/format.h"

#include <QDirIterator>
#include <QFileInfo>
#include <QPromise>
#include <QThread>

namespace aubs {

std::vector<LabelMetrics> labelMetrics(const metrics::PairedRecording &recording, const QStringList &predictionSets,
                                       const QString &annotationFile, const metrics::MetricOptions &options)
{
    const annotation::AnnotationSet set = annotation::readEaf(annotationFile);
    const Track gt = readTrack(recording.groundTruth);
    std::vector<std::pair<QString, Track>> predictions;
    for (int s = 0; s < predictionSets.size(); ++s)
        if (!recording.predictions.value(s).isEmpty())
            predictions.emplace_back(predictionSets[s], readTrack(recording.predictions[s]));
    // The annotations are on the ground truth's timeline (the .eaf of a take starts with it).
    const double spanEnd = gt.endTime() + annotation::samplePeriod(gt);
    std::vector<LabelMetrics> out;
    for (const annotation::Tier &tier : set.tiers) {
        if (tier.kind == annotation::TierKind::Point)
            continue;
        for (const QString &label : tier.labels()) {
            const auto windows = annotation::evaluationWindows(set, {{tier.name, {label}}}, {}, gt.startTime(), spanEnd);
            metrics::MetricOptions o = options;
            o.align.intervals = annotation::toMetricsIntervals(windows);
            if (o.align.intervals.empty())
                continue;  // the label lies outside the recording: nothing to score
            for (const auto &[name, prediction] : predictions) {
                try {
                    LabelMetrics m{tier.name, label, metrics::evaluate(gt, prediction, o)};
                    m.metrics.channels.clear();
                    m.metrics.key = recording.key;
                    m.metrics.predictionSet = name;
                    out.push_back(std::move(m));
                } catch (const std::invalid_argument &) {
                    // Shares no channel with the ground truth: the recording-level run reports it.
                }
            }
        }
    }
    return out;
}

namespace {

void run(QPromise<DatasetBatch> &promise, const DatasetRequest &request, const std::shared_ptr<std::atomic_bool> &cancel)
{
    DatasetBatch first;
    metrics::Pairing pairing;
    try {
        first.sources = request.sources.isEmpty() ? sourcesInFolder(request.folder) : request.sources;
        metrics::PairingInput input;
        input.groundTruthPath = first.sources->groundTruth;
        input.predictions = first.sources->predictions;
        pairing = metrics::pairFiles(input);
        first.annotationFiles = annotation::eafFilesByKey(QFileInfo(input.groundTruthPath).isDir()
                                                         ? input.groundTruthPath
                                                         : QFileInfo(input.groundTruthPath).path(),
                                                     input.groundTruthPattern);
    } catch (const FileError &e) {
        first.fatalError = e.toString();
        promise.addResult(std::move(first));
        return;
    }
    const QHash<QString, QString> annotations = first.annotationFiles;
    first.pairing = pairing;
    const int total = int(pairing.recordings.size());
    promise.setProgressRange(0, total);
    promise.addResult(std::move(first));

    metrics::RunControl control;
    control.jobs = request.jobs > 0 ? request.jobs : QThread::idealThreadCount();
    control.cancel = cancel.get();
    control.keepChannels = false;  // the table shows recording-level numbers; saves memory on thousands
    const size_t chunk = size_t(std::max(1, request.chunk));
    for (size_t from = 0; from < pairing.recordings.size(); from += chunk) {
        if (promise.isCanceled())
            cancel->store(true);
        if (cancel->load())
            break;
        const std::vector<metrics::PairedRecording> part(
            pairing.recordings.begin() + qsizetype(from),
            pairing.recordings.begin() + qsizetype(std::min(pairing.recordings.size(), from + chunk)));
        metrics::RunResult result = metrics::evaluatePairs(part, pairing.predictionSets, request.options, control);
        DatasetBatch batch;
        batch.recordings = std::move(result.recordings);
        batch.failures = std::move(result.failures);
        for (const metrics::PairedRecording &r : part) {
            const QString eaf = annotations.value(r.key.text);
            if (eaf.isEmpty() || cancel->load())
                continue;
            try {
                for (LabelMetrics &m : labelMetrics(r, pairing.predictionSets, eaf, request.options))
                    batch.labels.push_back(std::move(m));
            } catch (const FileError &e) {
                batch.failures.push_back({e.path(), e.toString()});
            }
        }
        promise.addResult(std::move(batch));
        promise.setProgressValue(int(from + part.size()));
    }
}

}  // namespace

DatasetJob startDatasetJob(DatasetRequest request)
{
    return DatasetJob::start(run, std::move(request));
}

}  // namespace aubs
