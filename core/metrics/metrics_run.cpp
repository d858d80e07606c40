#include "core/metrics/metrics_run.h"

#include "core/io/file_error.h"

#include <QJsonArray>

namespace aubs::metrics {

namespace {

// What a caller set per recording (the studio's offsets, rates and windows), for the settings
// a report's provenance shows: without it, two runs of the same files could differ unexplained.
QJsonArray givenRecordingsJson(const Pairing &paired)
{
    QJsonArray out;
    for (const PairedRecording &r : paired.recordings) {
        QJsonObject sets;
        for (int s = 0; s < paired.predictionSets.size(); ++s) {
            QJsonObject o;
            if (size_t(s) < r.predictionOffsets.size())
                o.insert(QStringLiteral("offset_seconds"), r.predictionOffsets[size_t(s)]);
            if (size_t(s) < r.predictionTracks.size() && r.predictionTracks[size_t(s)])
                o.insert(QStringLiteral("rate_hz"), r.predictionTracks[size_t(s)]->nominalRate());
            sets.insert(paired.predictionSets[s], o);
        }
        QJsonObject o{{QStringLiteral("key"), r.key.text}, {QStringLiteral("predictions"), sets}};
        if (r.groundTruthTrack)
            o.insert(QStringLiteral("ground_truth_rate_hz"), r.groundTruthTrack->nominalRate());
        if (r.restrictToWindows) {
            QJsonArray windows;
            for (const Interval &iv : r.windows)
                windows.append(QJsonArray{iv.start, iv.end});
            o.insert(QStringLiteral("windows"), windows);
        }
        out.append(o);
    }
    return out;
}

}  // namespace

MetricsRun runMetrics(const MetricsRequest &request, const RunControl &control, int shardIndex, int shardCount)
{
    const Pairing pairing = request.paired ? *request.paired : pairFiles(request.pairing);
    std::vector<PairedRecording> mine;
    for (size_t i = 0; i < pairing.recordings.size(); ++i)
        if (int(i % size_t(shardCount)) == shardIndex - 1)
            mine.push_back(pairing.recordings[i]);
    std::vector<FileFailure> windowFailures;
    if (request.attachWindows) {
        std::vector<PairedRecording> attached;
        for (PairedRecording &r : mine) {
            try {
                request.attachWindows(r);
                attached.push_back(std::move(r));
            } catch (const FileError &e) {
                windowFailures.push_back({e.path(), e.toString()});
            }
        }
        mine = std::move(attached);
    }
    RunResult run = evaluatePairs(mine, pairing.predictionSets, request.options, control);
    run.failures.insert(run.failures.begin(), windowFailures.begin(), windowFailures.end());
    MetricsRun out;
    out.result.takePairingReport(pairing);
    out.result.settings = settingsJson(request.options, request.bootstrap);
    if (request.paired)
        out.result.settings.insert(QStringLiteral("recordings_given"), givenRecordingsJson(*request.paired));
    out.result.recordings = std::move(run.recordings);
    out.result.failures = std::move(run.failures);
    out.summaries = summariseBySet(out.result.recordings, request.bootstrap);
    out.labels = summariseByLabel(out.result.recordings);
    return out;
}

}  // namespace aubs::metrics
