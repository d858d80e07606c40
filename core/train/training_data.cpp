#include "core/train/training_data.h"

#include "core/align/lag_estimator.h"
#include "core/align/lag_table.h"
#include "core/align/paper_correction.h"
#include "core/io/csv_reader.h"
#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/model/name_normaliser.h"
#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QSet>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

namespace aubs::train {

namespace {

// Messages name their context in full: lupdate takes a function returning infer::... for a member
// of a class `infer` and would misfile a Text::tr inside it.

// The window the export's moving average used (ModelInfo::movingAverageWindow, the paper's 6):
// a corrected pair cannot be shorter.
constexpr int kSmoothingWindow = 6;

// The model's input file: the 17 AU intensity columns, in any order, nothing else.
infer::FrameMatrix readAuFile(const QString &path)
{
    CsvReader csv = CsvReader::open(path);
    const QStringList header = csv.readHeader();
    const QStringList &aus = vocab::openFaceIntensityAus();
    std::vector<int> row(size_t(header.size()), -1);  // field -> input row
    QStringList seen;
    for (qsizetype f = 0; f < header.size(); ++f) {
        const auto au = names::actionUnit(header[f]);
        const int r = au ? int(aus.indexOf(*au)) : -1;
        if (r < 0)
            throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "column %1 is not one of the 17 AU intensities the model takes (the input of a "
                                     "corrected pair holds AU01_r ... AU45_r only)").arg(header[f]), csv.lineNumber(), f + 1);
        if (seen.contains(*au))
            throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "column %1 appears twice").arg(header[f]), csv.lineNumber(), f + 1);
        seen << *au;
        row[size_t(f)] = r;
    }
    if (seen.size() != aus.size()) {
        QStringList missing;
        for (const QString &a : aus)
            if (!seen.contains(a))
                missing << a;
        throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "the input lacks %1 of the 17 AU intensities: %2").arg(missing.size()).arg(missing.join(QStringLiteral(", "))),
                        csv.lineNumber());
    }
    infer::FrameMatrix m(aus.size(), Eigen::Index(std::max<qint64>(csv.countLines(), 1)));
    std::vector<std::string_view> fields;
    Eigen::Index frames = 0;
    while (csv.readRow(fields)) {
        if (fields.size() != row.size())
            throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "%1 fields, the header has %2").arg(fields.size()).arg(row.size()), csv.lineNumber());
        for (size_t f = 0; f < fields.size(); ++f) {
            float v;
            if (parseCell(fields[f], v) != CellStatus::Number)
                throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "%1 is %2, not a number: training needs every value (the export writes none "
                                         "missing)").arg(header[qsizetype(f)], fieldText(fields[f]).isEmpty() ? QCoreApplication::translate("aubs::train::TrainingData", "empty") : fieldText(fields[f])),
                                csv.lineNumber(), qint64(f) + 1);
            m(row[f], frames) = v;
        }
        ++frames;
    }
    m.conservativeResize(Eigen::NoChange, frames);
    return m;
}

// A track's channels (canonical names, all present) as channels x frames; NaN refused.
infer::FrameMatrix framesOf(const Track &t, const QStringList &channels, const QString &path)
{
    infer::FrameMatrix m(channels.size(), t.sampleCount());
    for (qsizetype r = 0; r < channels.size(); ++r) {
        const float *v = t.channelData(t.channelIndex(channels[r]));
        for (int i = 0; i < t.sampleCount(); ++i) {
            if (std::isnan(v[i]))
                throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "%1 has no value at frame %2: training needs every value").arg(channels[r]).arg(i + 1));
            m(r, i) = v[i];
        }
    }
    return m;
}

// The ground truth of a corrected pair: exactly the 52 blend shapes.
infer::FrameMatrix readGroundTruth(const QString &path)
{
    const Track t = readTrack(path);
    const QStringList &shapes = vocab::arkitLiveLinkOrder();
    QStringList missing, extra;
    for (const QString &s : shapes)
        if (t.channelIndex(s) < 0)
            missing << s;
    for (const QString &c : t.channelNames())
        if (!shapes.contains(c))
            extra << c;
    if (!missing.isEmpty())
        throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "the ground truth lacks %1 of the 52 blend shapes: %2").arg(missing.size()).arg(missing.join(QStringLiteral(", "))));
    if (!extra.isEmpty())
        throw FileError(path, QCoreApplication::translate("aubs::train::TrainingData", "channels beyond the 52 blend shapes (%1): every pair must have the same channels, "
                                 "as the export writes them").arg(extra.join(QStringLiteral(", "))));
    return framesOf(t, shapes, path);
}

// <key> -> file, for the *.csv of one folder.
QHash<QString, QString> csvByKey(const QString &dir)
{
    QHash<QString, QString> out;
    for (const QFileInfo &f : QDir(dir).entryInfoList({QStringLiteral("*.csv")}, QDir::Files, QDir::Name))
        out.insert(f.fileName().chopped(4), f.filePath());
    return out;
}

// Runs read(i) for every i on the jobs' threads, in index order per thread. Stops early on
// cancel (throws DataCancelled) and on an error, rethrowing the error of the lowest index (all
// lower indices have run, so the same bad file is named whatever the threads did).
void readAll(qsizetype count, const DataOptions &options, const std::function<void(qsizetype)> &read)
{
    std::mutex mutex;
    qsizetype done = 0, failedAt = count;
    std::exception_ptr failure;
    std::atomic_bool cancelled{false};
    infer::parallelFor(int(count), options.jobs, [&](int i) {
        {
            const std::lock_guard lock(mutex);
            if (i > failedAt)
                return;
        }
        if (options.cancel && options.cancel->load()) {
            cancelled = true;
            return;
        }
        try {
            read(i);
        } catch (...) {
            const std::lock_guard lock(mutex);
            if (i < failedAt) {
                failedAt = i;
                failure = std::current_exception();
            }
            return;
        }
        const std::lock_guard lock(mutex);
        ++done;
        if (options.progress)
            options.progress(done, count);
    });
    if (failure)
        std::rethrow_exception(failure);
    if (cancelled)
        throw DataCancelled{};
}

void checkLength(const TrainingPair &p)
{
    if (p.input.cols() != p.target.cols())
        throw FileError(p.targetPath, QCoreApplication::translate("aubs::train::TrainingData", "%1 frames, its input %2 has %3: the two files of a corrected pair have the same "
                                         "number of frames").arg(p.target.cols()).arg(p.inputPath).arg(p.input.cols()));
    if (p.input.cols() < kSmoothingWindow)
        throw FileError(p.inputPath, QCoreApplication::translate("aubs::train::TrainingData", "%1 frames, fewer than the %2-frame moving average of the paper's preprocessing needs")
                                         .arg(p.input.cols()).arg(kSmoothingWindow));
}

}  // namespace

qint64 TrainingData::frames() const
{
    qint64 n = 0;
    for (const TrainingPair &p : pairs)
        n += p.input.cols();
    return n;
}

QStringList TrainingData::keys() const
{
    QStringList out;
    for (const TrainingPair &p : pairs)
        out << p.key;
    return out;
}

const TrainingPair *TrainingData::find(const QString &key) const
{
    const auto it = std::lower_bound(pairs.begin(), pairs.end(), key, [](const TrainingPair &p, const QString &k) { return p.key < k; });
    return it != pairs.end() && it->key == key ? &*it : nullptr;
}

TrainingData readPairsFolder(const QString &dir, const DataOptions &options)
{
    const QString auDir = QDir(dir).filePath(QStringLiteral("au")), gtDir = QDir(dir).filePath(QStringLiteral("ground_truth"));
    if (!QFileInfo(auDir).isDir() || !QFileInfo(gtDir).isDir())
        throw FileError(dir, QCoreApplication::translate("aubs::train::TrainingData", "not a folder of corrected pairs: expected au/ and ground_truth/ in it (as `aubs lag "
                                "--export-aligned DIR` writes them)"));
    const QHash<QString, QString> au = csvByKey(auDir), gt = csvByKey(gtDir);
    QStringList keys = au.keys();
    keys.sort();
    for (const QString &k : keys)
        if (!gt.contains(k))
            throw FileError(au.value(k), QCoreApplication::translate("aubs::train::TrainingData", "no ground_truth/%1.csv for this input: a recording is missing its ground truth").arg(k));
    for (auto it = gt.begin(); it != gt.end(); ++it)
        if (!au.contains(it.key()))
            throw FileError(it.value(), QCoreApplication::translate("aubs::train::TrainingData", "no au/%1.csv for this ground truth: a recording is missing its input").arg(it.key()));
    if (keys.isEmpty())
        throw FileError(dir, QCoreApplication::translate("aubs::train::TrainingData", "no corrected pair in au/ and ground_truth/"));
    if (keys.size() > kMaxSplitKeys)
        throw FileError(dir, QCoreApplication::translate("aubs::train::TrainingData", "more than %1 recordings").arg(kMaxSplitKeys));

    TrainingData data;
    data.sources << QFileInfo(dir).absoluteFilePath();
    data.pairs.resize(size_t(keys.size()));
    readAll(keys.size(), options, [&](qsizetype i) {
        TrainingPair &p = data.pairs[size_t(i)];
        p.key = keys[i];
        p.inputPath = au.value(p.key);
        p.targetPath = gt.value(p.key);
        p.input = readAuFile(p.inputPath);
        p.target = readGroundTruth(p.targetPath);
        checkLength(p);
    });
    return data;
}

TrainingData readOpenFaceArkit(const QString &openFaceDir, const QString &arkitDir, const DataOptions &options)
{
    const align::Pairing pairing = align::pairLagFiles(openFaceDir, arkitDir, KeyPattern::paper(), align::paperArkitKeyPattern());
    TrainingData data;
    data.sources << QFileInfo(openFaceDir).absoluteFilePath() << QFileInfo(arkitDir).absoluteFilePath();
    for (const QString &p : pairing.unpairedOpenFace)
        data.notes << QCoreApplication::translate("aubs::train::TrainingData", "left out, no ARKit capture with its key: %1").arg(p);
    for (const QString &p : pairing.unpairedArkit)
        data.notes << QCoreApplication::translate("aubs::train::TrainingData", "left out, no OpenFace file with its key: %1").arg(p);
    for (const QString &p : pairing.duplicates)
        data.notes << QCoreApplication::translate("aubs::train::TrainingData", "left out, a second file for a key already taken: %1").arg(p);
    if (pairing.pairs.empty())
        throw FileError(openFaceDir, QCoreApplication::translate("aubs::train::TrainingData", "no OpenFace file pairs with an ARKit capture of %1 by key").arg(arkitDir));
    if (pairing.pairs.size() > size_t(kMaxSplitKeys))
        throw FileError(openFaceDir, QCoreApplication::translate("aubs::train::TrainingData", "more than %1 recordings").arg(kMaxSplitKeys));

    std::vector<std::optional<TrainingPair>> read(pairing.pairs.size());
    std::vector<QString> notes(pairing.pairs.size());
    const align::LagOptions lag = align::paperPreset();
    readAll(qsizetype(pairing.pairs.size()), options, [&](qsizetype i) {
        const align::LagPairFiles &files = pairing.pairs[size_t(i)];
        const Track openFace = readTrack(files.openFacePath);
        const Track arkit = readTrack(files.arkitPath);
        if (std::abs(openFace.sampleCount() - arkit.sampleCount()) > align::kOutlierFrameDifference) {
            notes[size_t(i)] = QCoreApplication::translate("aubs::train::TrainingData", "left out as the paper's outlier (%1 OpenFace frames, %2 ARKit frames): %3")
                                   .arg(openFace.sampleCount()).arg(arkit.sampleCount()).arg(files.key);
            return;
        }
        const align::LagEstimate e = align::estimateLag(openFace, arkit, lag);
        const align::AlignedPair aligned = align::paperCorrection(openFace, arkit, e.maxLag);
        TrainingPair p{files.key, framesOf(aligned.reference, vocab::openFaceIntensityAus(), files.openFacePath),
                       framesOf(aligned.target, vocab::arkitLiveLinkOrder(), files.arkitPath), files.openFacePath,
                       files.arkitPath};
        checkLength(p);
        const int invalid = openFace.invalidCount() + arkit.invalidCount();
        if (invalid > 0)
            notes[size_t(i)] = QCoreApplication::translate("aubs::train::TrainingData", "%1 invalid frames used as read (as the paper did): %2").arg(invalid).arg(files.key);
        read[size_t(i)] = std::move(p);
    });
    for (size_t i = 0; i < read.size(); ++i) {
        if (!notes[i].isEmpty())
            data.notes << notes[i];
        if (read[i])
            data.pairs.push_back(std::move(*read[i]));
    }
    if (data.pairs.empty())
        throw FileError(openFaceDir, QCoreApplication::translate("aubs::train::TrainingData", "every pair is an outlier: nothing to train on"));
    return data;
}

qint64 SplitPart::frames() const
{
    qint64 n = 0;
    for (const TrainingSequence &s : sequences)
        n += s.input.cols();
    return n;
}

SplitData takeSplit(TrainingData &&data, const Split &split, const QString &splitPath)
{
    QHash<QString, TrainingPair *> byKey;
    for (TrainingPair &p : data.pairs)
        byKey.insert(p.key, &p);
    QStringList missing;
    QSet<QString> taken;
    for (const QStringList *keys : {&split.train, &split.validation, &split.test})
        for (const QString &k : *keys) {
            if (!byKey.contains(k))
                missing << k;
            if (taken.contains(k))
                throw FileError(splitPath, QCoreApplication::translate("aubs::train::TrainingData", "key %1 is in two parts of the split").arg(k));
            taken.insert(k);
        }
    if (!missing.isEmpty())
        throw FileError(splitPath, QCoreApplication::translate("aubs::train::TrainingData", "names %1 recordings the data lacks (%2): %3%4")
                                       .arg(missing.size())
                                       .arg(data.sources.join(QStringLiteral(", ")))
                                       .arg(missing.mid(0, 5).join(QStringLiteral(", ")))
                                       .arg(missing.size() > 5 ? QStringLiteral(", ...") : QString()));
    SplitData out;
    const std::pair<const QStringList *, SplitPart *> parts[] = {
        {&split.train, &out.train}, {&split.validation, &out.validation}, {&split.test, &out.test}};
    for (const auto &[keys, part] : parts)
        for (const QString &k : *keys) {
            TrainingPair &p = *byKey.value(k);
            part->sequences.push_back({std::move(p.input), std::move(p.target)});
            part->keys << k;
            part->inputPaths << p.inputPath;
            part->targetPaths << p.targetPath;
        }
    data.pairs.clear();
    return out;
}

}  // namespace aubs::train
