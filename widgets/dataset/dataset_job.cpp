#include "widgets/dataset/dataset_job.h"

#include "core/annotation/eaf.h"
#include "core/annotation/intervals.h"
#include "core/annotation/metrics_windows.h"
#include "core/annotation/recording_windows.h"
#include "core/io/file_error.h"
#include "core/metrics/metrics_run.h"

#include <QDirIterator>
#include <QFileInfo>
#include <QPromise>
#include <QThread>
#include <limits>
#include <tuple>

namespace aubs {

namespace {

// One window set per label of every interval tier, attached to the recording so that
// evaluatePairs scores the labels while it has the tracks in memory (each file is read once).
// Returns (tier, label) per attached window set, in order.
std::vector<std::pair<QString, QString>> attachLabelWindows(metrics::PairedRecording &recording, const QString &annotationFile)
{
    const annotation::AnnotationSet set = annotation::readEaf(annotationFile);
    constexpr double kAll = std::numeric_limits<double>::infinity();
    std::vector<std::pair<QString, QString>> names;
    for (const annotation::Tier &tier : set.tiers) {
        if (tier.kind == annotation::TierKind::Point)
            continue;
        for (const QString &label : tier.labels()) {
            const auto windows = annotation::evaluationWindows(set, {{tier.name, {label}}}, {}, -kAll, kAll);
            recording.labelWindows.emplace_back(QString::number(names.size()), annotation::toMetricsIntervals(windows));
            names.emplace_back(tier.name, label);
        }
    }
    return names;
}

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
        // One chunk is one run of core's runMetrics (the path every number takes), over the
        // recordings paired above, without bootstrap intervals (the panel summarises itself).
        metrics::MetricsRequest part;
        part.paired = metrics::Pairing{};
        part.paired->predictionSets = pairing.predictionSets;
        part.paired->recordings.assign(pairing.recordings.begin() + qsizetype(from),
                                       pairing.recordings.begin() + qsizetype(std::min(pairing.recordings.size(), from + chunk)));
        part.options = request.options;
        part.bootstrap.resamples = 0;
        DatasetBatch batch;
        QHash<QString, std::vector<std::pair<QString, QString>>> labelNames;  // key -> (tier, label) per window set
        // An unreadable .eaf is listed, and the recording is still scored (without labels).
        part.attachWindows = [&](metrics::PairedRecording &r) {
            const QString eaf = annotations.value(r.key.text);
            if (eaf.isEmpty())
                return;
            try {
                labelNames.insert(r.key.text, attachLabelWindows(r, eaf));
            } catch (const FileError &e) {
                batch.failures.push_back({e.path(), e.toString()});
            }
        };
        metrics::MetricsRun result = metrics::runMetrics(part, control);
        for (metrics::RecordingMetrics &m : result.result.recordings) {
            const auto &names = labelNames[m.key.text];
            for (const metrics::LabelScores &l : m.labels) {
                LabelMetrics lm;
                std::tie(lm.tier, lm.label) = names.at(size_t(l.label.toInt()));
                lm.metrics.key = m.key;
                lm.metrics.predictionSet = m.predictionSet;
                lm.metrics.groundTruthPath = m.groundTruthPath;
                lm.metrics.predictionPath = m.predictionPath;
                lm.metrics.frames = l.frames;
                lm.metrics.overall = l.scores;
                batch.labels.push_back(std::move(lm));
            }
            m.labels.clear();
        }
        batch.recordings = std::move(result.result.recordings);
        batch.failures.insert(batch.failures.end(), result.result.failures.begin(), result.result.failures.end());
        promise.addResult(std::move(batch));
        promise.setProgressValue(int(from + part.paired->recordings.size()));
    }
}

}  // namespace

DatasetJob startDatasetJob(DatasetRequest request)
{
    return DatasetJob::start(run, std::move(request));
}

}  // namespace aubs
