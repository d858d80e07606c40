#include "core/metrics/metrics_run.h"

#include "core/io/file_error.h"

namespace aubs::metrics {

MetricsRun runMetrics(const MetricsRequest &request, const RunControl &control, int shardIndex, int shardCount)
{
    const Pairing pairing = pairFiles(request.pairing);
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
    out.result.recordings = std::move(run.recordings);
    out.result.failures = std::move(run.failures);
    out.summaries = summariseBySet(out.result.recordings, request.bootstrap);
    out.labels = summariseByLabel(out.result.recordings);
    return out;
}

}  // namespace aubs::metrics
