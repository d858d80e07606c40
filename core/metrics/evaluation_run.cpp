#include "core/metrics/evaluation_run.h"

#include "core/io/file_error.h"
#include "core/io/batch_loader.h"

#include <QCoreApplication>
#include <QHash>
#include <atomic>
#include <thread>

namespace aubs::metrics {

namespace {

struct Outcome {
    std::vector<RecordingMetrics> rows;
    std::vector<FileFailure> failures;
};

// Recordings are loaded in chunks through io's batch loader, so memory holds one chunk of tracks
// (the paper's 3,780 recordings would not all fit comfortably) and each chunk is read in parallel.
constexpr size_t kChunk = 64;

Outcome evaluateOne(const PairedRecording &r, const QStringList &sets, const MetricOptions &options, bool keepChannels,
                    const std::function<const LoadedTrack &(const QString &)> &loaded)
{
    Outcome out;
    const LoadedTrack &gt = loaded(r.groundTruth);
    if (!gt.ok()) {
        if (gt.error)
            out.failures.push_back({r.groundTruth, gt.error->toString()});
        return out;
    }
    // Annotation windows replace the options' intervals (the command line refuses both at once).
    MetricOptions windowed = options;
    if (r.restrictToWindows) {
        if (r.windows.empty()) {
            out.failures.push_back({r.groundTruth, QStringLiteral("%1: no frames inside the selected annotation windows")
                                                       .arg(r.key.text)});
            return out;
        }
        windowed.align.intervals = r.windows;
    }
    for (int s = 0; s < sets.size(); ++s) {
        const QString &path = r.predictions.value(s);
        if (path.isEmpty())
            continue;
        const LoadedTrack &pred = loaded(path);
        if (!pred.ok()) {
            if (pred.error)
                out.failures.push_back({path, pred.error->toString()});
            continue;
        }
        try {
            RecordingMetrics m = evaluate(*gt.track, *pred.track, windowed);
            for (const auto &[label, windows] : r.labelWindows) {
                if (windows.empty())
                    continue;
                MetricOptions byLabel = options;
                byLabel.align.intervals = windows;
                const AlignedPair a = align(*gt.track, *pred.track, byLabel.align);
                if (a.frames() > 0)
                    m.labels.push_back({label, a.frames(), pooledScores(a.groundTruth, a.prediction, options.activation)});
            }
            m.key = r.key;
            m.predictionSet = sets[s];
            m.groundTruthPath = r.groundTruth;
            m.predictionPath = path;
            if (!keepChannels)
                m.channels.clear();
            out.rows.push_back(std::move(m));
        } catch (const std::invalid_argument &e) {
            out.failures.push_back({path, QStringLiteral("%1: %2").arg(path, QString::fromUtf8(e.what()))});
        }
    }
    return out;
}

}  // namespace

RunResult evaluatePairs(const std::vector<PairedRecording> &recordings, const QStringList &predictionSets,
                        const MetricOptions &options, const RunControl &control)
{
    RunResult result;
    const int total = int(recordings.size());
    const int jobs = std::max(1, control.jobs);
    for (size_t first = 0; first < recordings.size(); first += kChunk) {
        if (control.cancel && control.cancel->load()) {
            result.cancelled = true;
            break;
        }
        const size_t last = std::min(recordings.size(), first + kChunk);
        QStringList paths;
        for (size_t i = first; i < last; ++i) {
            paths << recordings[i].groundTruth;
            for (const QString &p : recordings[i].predictions)
                if (!p.isEmpty())
                    paths << p;
        }
        BatchLoadOptions load;
        load.jobs = jobs;
        load.cancel = control.cancel;
        const std::vector<LoadedTrack> tracks = loadTracks(paths, load);
        QHash<QString, size_t> index;
        for (size_t i = 0; i < tracks.size(); ++i)
            index.insert(tracks[i].path, i);
        const auto loaded = [&](const QString &path) -> const LoadedTrack & { return tracks[index.value(path)]; };

        // Scoring is cheap next to reading; the same workers split it by recording.
        std::vector<Outcome> outcomes(last - first);
        std::atomic_size_t next{first};
        auto worker = [&] {
            for (size_t i = next++; i < last; i = next++)
                outcomes[i - first] = evaluateOne(recordings[i], predictionSets, options, control.keepChannels, loaded);
        };
        std::vector<std::thread> threads;
        for (int t = 1; t < std::min<int>(jobs, int(last - first)); ++t)
            threads.emplace_back(worker);
        worker();
        for (auto &t : threads)
            t.join();
        for (size_t i = first; i < last; ++i) {
            Outcome &o = outcomes[i - first];
            for (RecordingMetrics &m : o.rows)
                result.recordings.push_back(std::move(m));
            for (FileFailure &f : o.failures)
                result.failures.push_back(std::move(f));
            if (tracks[index.value(recordings[i].groundTruth)].cancelled)
                result.cancelled = true;
            if (control.progress)
                control.progress(int(i + 1), total, recordings[i].key.text);
        }
    }
    return result;
}

}  // namespace aubs::metrics
