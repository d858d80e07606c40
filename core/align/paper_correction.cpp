#include "core/align/paper_correction.h"

#include "core/align/smoothing.h"
#include "core/io/atomic_write.h"
#include "core/io/blendshape_writer.h"
#include "core/io/file_error.h"
#include "core/model/vocabulary.h"

#include <QDir>
#include <QFileInfo>
#include <charconv>
#include <string>

namespace aubs::align {

namespace {

// The named channels, each moving-averaged (mean fill), scaled, rows [first, first + rows).
Track smoothedSlice(const Track &t, const QStringList &channels, double scale, int window, int first, int rows)
{
    ChannelMatrix out(rows, channels.size());
    std::vector<double> x(size_t(t.sampleCount()));
    for (int c = 0; c < channels.size(); ++c) {
        const int src = t.channelIndex(channels[c]);
        const float *data = t.channelData(src);
        for (int i = 0; i < t.sampleCount(); ++i)
            x[size_t(i)] = double(data[i]) * scale;
        std::vector<double> y;
        try {
            y = trailingMovingAverageMeanFill(x, window);
        } catch (const std::invalid_argument &e) {
            throw FileError(t.source().path, channels[c] + QStringLiteral(": ") + QString::fromUtf8(e.what()));
        }
        for (int i = 0; i < rows; ++i)
            out(i, c) = float(y[size_t(first + i)]);
    }
    std::vector<double> time(t.timestamps().begin() + first, t.timestamps().begin() + first + rows);
    Track s(channels, std::move(out), std::move(time), t.nominalRate(), t.kind());
    s.setSource(t.source());
    return s;
}

void requireChannels(const Track &t, const QStringList &channels)
{
    QStringList missing;
    for (const QString &c : channels)
        if (t.channelIndex(c) < 0)
            missing << c;
    if (!missing.isEmpty())
        throw FileError(t.source().path, QStringLiteral("the paper's layout needs %1 more channels: %2")
                                             .arg(missing.size())
                                             .arg(missing.join(QStringLiteral(", "))));
}

// The AU side (io/ writes blend-shape layouts only): header, then one row per sample.
void writeAuCsv(const QString &path, const Track &t)
{
    const QStringList &header = t.channelNames();
    std::string text = header.join(QLatin1Char(',')).toStdString() + '\n';
    char buffer[32];
    for (int i = 0; i < t.sampleCount(); ++i) {
        for (int c = 0; c < t.channelCount(); ++c) {
            if (c)
                text += ',';
            // Shortest text that reads back as the same float32 (as the paper's files are written).
            const auto r = std::to_chars(buffer, buffer + sizeof buffer, t.value(i, c));
            text.append(buffer, r.ptr);
        }
        text += '\n';
    }
    writeFileAtomically(path, QByteArray(text.data(), qsizetype(text.size())));
}

}  // namespace

AlignedPair paperCorrection(const Track &openFace, const Track &arkit, int maxLag, int window)
{
    const QStringList aus = vocab::openFaceIntensityAus();
    const QStringList shapes = vocab::arkitLiveLinkOrder();
    requireChannels(openFace, aus);
    requireChannels(arkit, shapes);
    const int drop = std::abs(maxLag);
    const int rows = std::min(openFace.sampleCount(), arkit.sampleCount() - drop);
    if (rows <= 0)
        throw FileError(arkit.source().path, QStringLiteral("dropping %1 leading rows of %2 leaves nothing to pair")
                                                 .arg(drop)
                                                 .arg(arkit.sampleCount()));
    return {smoothedSlice(openFace, aus, 1.0 / 5.0, window, 0, rows),
            smoothedSlice(arkit, shapes, 1.0, window, drop, rows)};
}

QStringList paperPairFiles(const QString &dir, const QString &key)
{
    return {QDir(dir).filePath(QStringLiteral("ground_truth/") + key + QStringLiteral(".csv")),
            QDir(dir).filePath(QStringLiteral("au/") + key + QStringLiteral(".csv"))};
}

void writePaperPair(const QString &dir, const QString &key, const AlignedPair &pair)
{
    const QStringList files = paperPairFiles(dir, key);
    for (const QString &file : files)
        if (!QDir().mkpath(QFileInfo(file).path()))
            throw FileError(QFileInfo(file).path(), QStringLiteral("cannot create the folder"));
    writePaperCsv(pair.target, files[0]);
    writeAuCsv(files[1], pair.reference);
}

}  // namespace aubs::align
