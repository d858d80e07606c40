#include "core/align/lag_table.h"

#include "core/align/paper_correction.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/io/format.h"

#include <QDirIterator>
#include <QFileInfo>
#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

namespace aubs::align {

KeyPattern paperArkitKeyPattern()
{
    return KeyPattern(QStringLiteral(
        "^(?<participant>.+)_(?:ita|vowel)_(?<volume>[^_]+)_(?<script>.+)_whole\\.csv$"));
}

QString pairingKey(const RecordingKey &key)
{
    if (key.participant.isEmpty() && key.volume.isEmpty() && key.script.isEmpty())
        return key.text;
    return key.participant + QLatin1Char('!') + key.volume + QLatin1Char('!') + key.script;
}

namespace {

struct Found {
    QString path;
    RecordingKey key;
};

std::map<QString, Found> scan(const QString &dir, const KeyPattern &pattern, QStringList &ignored,
                              QStringList &duplicates)
{
    if (!QFileInfo(dir).isDir())
        throw FileError(dir, QStringLiteral("not a folder"));
    QStringList paths;
    QDirIterator it(dir, {QStringLiteral("*.csv")}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        paths << it.next();
    paths.sort();  // a stable order whatever the file system lists first
    std::map<QString, Found> byKey;
    for (const QString &p : paths) {
        const auto key = pattern.match(p);
        if (!key) {
            ignored << p;
            continue;
        }
        const QString k = pairingKey(*key);
        if (!byKey.emplace(k, Found{p, *key}).second)
            duplicates << p;
    }
    return byKey;
}

QString number(double v)
{
    if (std::isinf(v))
        return v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    if (std::isnan(v))
        return QString();
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest exact, as pandas writes
    return QString::fromLatin1(buffer, int(r.ptr - buffer));
}

}  // namespace

Pairing pairLagFiles(const QString &openFaceDir, const QString &arkitDir, const KeyPattern &openFacePattern,
                     const KeyPattern &arkitPattern)
{
    Pairing p;
    std::map<QString, Found> of = scan(openFaceDir, openFacePattern, p.ignored, p.duplicates);
    std::map<QString, Found> ar = scan(arkitDir, arkitPattern, p.ignored, p.duplicates);
    for (const auto &[key, f] : of) {
        const auto partner = ar.find(key);
        if (partner == ar.end()) {
            p.unpairedOpenFace << f.path;
            continue;
        }
        p.pairs.push_back({key, f.key, f.path, partner->second.path});
        ar.erase(partner);
    }
    for (const auto &[key, f] : ar)
        p.unpairedArkit << f.path;
    return p;
}

LagRow computeLagRow(const LagPairFiles &pair, const LagBatchOptions &options)
{
    LagRow row;
    row.files = pair;
    row.participantId = pair.parts.participant.isEmpty() ? QFileInfo(pair.openFacePath).dir().dirName()
                                                         : pair.parts.participant;
    const QString arkitName = QFileInfo(pair.arkitPath).fileName();
    const qsizetype cut = arkitName.lastIndexOf(QLatin1Char('_'));  // the paper: rsplit("_", 1)[0]
    row.blendshapeScriptId = cut > 0 ? arkitName.left(cut) : QFileInfo(pair.arkitPath).completeBaseName();
    try {
        // Only the channels the lag needs are parsed (2 of 61 in a capture), unless the whole
        // aligned pair is exported.
        ReadOptions read;
        if (options.exportAlignedDir.isEmpty())
            for (const ChannelPair &p : options.lag.pairs)
                read.channels << p.reference << p.target;
        const Track openFace = readTrack(pair.openFacePath, Format::Unknown, read);
        const Track arkit = readTrack(pair.arkitPath, Format::Unknown, read);
        row.estimate = estimateLag(openFace, arkit, options.lag);
        row.outlier = std::abs(openFace.sampleCount() - arkit.sampleCount()) > kOutlierFrameDifference;
        if (!options.exportAlignedDir.isEmpty() && !row.outlier)
            writePaperPair(options.exportAlignedDir, pair.key, paperCorrection(openFace, arkit, row.estimate.maxLag));
    } catch (const FileError &e) {
        row.error = e.toString();
    } catch (const std::exception &e) {
        row.error = pair.key + QStringLiteral(": ") + QString::fromUtf8(e.what());
    }
    return row;
}

std::vector<LagRow> computeLagTable(const std::vector<LagPairFiles> &pairs, const LagBatchOptions &options,
                                    const LagProgress &progress, const std::atomic_bool *cancel)
{
    std::vector<LagRow> rows(pairs.size());
    std::atomic<size_t> next{0};
    std::mutex progressMutex;
    qsizetype done = 0;
    auto work = [&] {
        for (size_t i; (i = next.fetch_add(1)) < pairs.size();) {
            if (cancel && cancel->load()) {
                rows[i].files = pairs[i];
                rows[i].error = pairs[i].key + QStringLiteral(": cancelled");
                continue;
            }
            rows[i] = computeLagRow(pairs[i], options);
            if (progress) {
                const std::lock_guard lock(progressMutex);
                progress(++done, qsizetype(pairs.size()), pairs[i].key);
            }
        }
    };
    const int threads = std::max(1, std::min<int>(options.jobs, int(pairs.size())));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread &t : pool)
        t.join();
    return rows;
}

QString lagTableText(const std::vector<LagRow> &rows, bool confidence)
{
    QString text = QStringLiteral("participant_id,blendshape_scriptID,average_frame_rate_OF,average_frame_rate_ARKIT,"
                                  "n_frames_OF,n_frame_ARKIT,max_lag,delay_ms,max_corr,outlier");
    if (confidence)
        text += QStringLiteral(",offset_s,peak_ncc,peak_ratio");
    text += QLatin1Char('\n');
    for (const LagRow &r : rows) {
        if (!r.error.isEmpty())
            continue;
        const LagEstimate &e = r.estimate;
        QStringList cells{r.participantId, r.blendshapeScriptId, number(e.referenceRateHz), number(e.targetRateHz),
                          QString::number(e.referenceSamples), QString::number(e.targetSamples),
                          QString::number(e.maxLag), number(e.delaySeconds), number(e.maxCorr),
                          r.outlier ? QStringLiteral("1") : QStringLiteral("0")};
        if (confidence)
            cells << number(e.offsetSeconds) << number(e.peakNcc) << number(e.peakRatio);
        text += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return text;
}

void writeLagTable(const QString &path, const std::vector<LagRow> &rows, bool confidence)
{
    const QByteArray bytes = lagTableText(rows, confidence).toUtf8();
    writeFileAtomically(path, bytes);
}

}  // namespace aubs::align
