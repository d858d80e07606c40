#include "core/metrics/evaluation_run.h"

#include "core/io/file_error.h"
#include "core/io/batch_loader.h"
#include "core/io/format.h"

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

// A track of r: held in memory, else loaded by the chunk's batch (null after an error, reported).
using TrackLookup = std::function<std::shared_ptr<const Track>(const std::shared_ptr<const Track> &inMemory,
                                                               const QString &path, std::vector<FileFailure> &failures)>;

Outcome evaluateOne(const PairedRecording &r, const QStringList &sets, const MetricOptions &options, bool keepChannels,
                    const TrackLookup &trackOf)
{
    Outcome out;
    const std::shared_ptr<const Track> gt = trackOf(r.groundTruthTrack, r.groundTruth, out.failures);
    if (!gt)
        return out;
    // Annotation windows replace the options' intervals (the command line refuses both at once).
    if (r.restrictToWindows && r.windows.empty()) {
        out.failures.push_back({r.groundTruth, QStringLiteral("%1: no frames inside the selected annotation windows")
                                                   .arg(r.key.text)});
        return out;
    }
    for (int s = 0; s < sets.size(); ++s) {
        const QString &path = r.predictions.value(s);
        const std::shared_ptr<const Track> memory = size_t(s) < r.predictionTracks.size() ? r.predictionTracks[size_t(s)] : nullptr;
        if (path.isEmpty() && !memory)
            continue;
        const std::shared_ptr<const Track> pred = trackOf(memory, path, out.failures);
        if (!pred)
            continue;
        const QString name = path.isEmpty() ? sets[s] : path;
        try {
            const MetricOptions own = optionsFor(r, s, options);
            RecordingMetrics m = evaluate(*gt, *pred, own);
            for (const auto &[label, windows] : r.labelWindows) {
                if (windows.empty())
                    continue;
                AlignOptions byLabel = own.align;
                byLabel.intervals = windows;
                const AlignedPair a = align(*gt, *pred, byLabel);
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
            out.failures.push_back({name, QStringLiteral("%1: %2").arg(name, QString::fromUtf8(e.what()))});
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
            const PairedRecording &r = recordings[i];
            if (!r.groundTruthTrack)
                paths << r.groundTruth;
            for (int s = 0; s < r.predictions.size(); ++s)
                if (!r.predictions[s].isEmpty() && !(size_t(s) < r.predictionTracks.size() && r.predictionTracks[size_t(s)]))
                    paths << r.predictions[s];
        }
        BatchLoadOptions load;
        load.jobs = jobs;
        load.cancel = control.cancel;
        const std::vector<LoadedTrack> tracks = loadTracks(paths, load);
        QHash<QString, size_t> index;
        for (size_t i = 0; i < tracks.size(); ++i)
            index.insert(tracks[i].path, i);
        const TrackLookup trackOf = [&](const std::shared_ptr<const Track> &inMemory, const QString &path,
                                        std::vector<FileFailure> &failures) -> std::shared_ptr<const Track> {
            if (inMemory)
                return inMemory;
            const LoadedTrack &t = tracks[index.value(path)];
            if (t.error)
                failures.push_back({path, t.error->toString()});
            return t.track;
        };

        // Scoring is cheap next to reading; the same workers split it by recording.
        std::vector<Outcome> outcomes(last - first);
        std::atomic_size_t next{first};
        auto worker = [&] {
            for (size_t i = next++; i < last; i = next++)
                outcomes[i - first] = evaluateOne(recordings[i], predictionSets, options, control.keepChannels, trackOf);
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
            if (const auto t = index.constFind(recordings[i].groundTruth); t != index.cend() && tracks[*t].cancelled)
                result.cancelled = true;
            if (control.progress)
                control.progress(int(i + 1), total, recordings[i].key.text);
        }
    }
    return result;
}

MetricOptions optionsFor(const PairedRecording &r, int set, const MetricOptions &options)
{
    MetricOptions own = options;
    if (r.restrictToWindows)
        own.align.intervals = r.windows;
    if (size_t(set) < r.predictionOffsets.size())
        own.align.predictionOffset += r.predictionOffsets[size_t(set)];
    return own;
}

std::shared_ptr<const Track> groundTruthOf(const PairedRecording &r)
{
    return r.groundTruthTrack ? r.groundTruthTrack : std::make_shared<const Track>(readTrack(r.groundTruth));
}

std::shared_ptr<const Track> predictionOf(const PairedRecording &r, int set)
{
    if (size_t(set) < r.predictionTracks.size() && r.predictionTracks[size_t(set)])
        return r.predictionTracks[size_t(set)];
    return std::make_shared<const Track>(readTrack(r.predictions.value(set)));
}

}  // namespace aubs::metrics
