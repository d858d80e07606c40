#include "core/io/blendshape_writer.h"

#include "core/io/blendshape_columns.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/io/timecode.h"
#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <charconv>
#include <cmath>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

void appendFloat(QByteArray &out, float v)
{
    if (std::isnan(v))
        return;  // an empty cell: missing
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, end - buf);
}

// Source column of each output channel (-1: absent), and warnings for the absent ones.
std::vector<int> sourceColumns(const Track &track, const QStringList &channels, QStringList &warnings)
{
    std::vector<int> cols;
    QStringList absentShapes, absentRotations;
    for (const QString &c : channels) {
        cols.push_back(track.channelIndex(c));
        if (cols.back() < 0)
            (vocab::isRotation(c) ? absentRotations : absentShapes) << c;
    }
    if (absentShapes.size() == vocab::arkitLiveLinkOrder().size())
        throw FileError(track.source().path, Text::tr("the track has no ARKit blend-shape channel to write"));
    if (!absentShapes.isEmpty())
        warnings << Text::tr("blend shapes absent from the track written as 0: %1").arg(absentShapes.join(QLatin1String(", ")));
    if (!absentRotations.isEmpty() && absentRotations.size() < vocab::rotationChannels().size())
        warnings << Text::tr("rotations absent from the track written as 0: %1").arg(absentRotations.join(QLatin1String(", ")));
    return cols;
}

void appendHeader(QByteArray &out, const QStringList &channels)
{
    for (qsizetype i = 0; i < channels.size(); ++i) {
        if (i)
            out += ',';
        out += vocab::liveLinkName(channels[i]).toUtf8();
    }
    out += '\n';
}

void appendValues(QByteArray &out, const Track &track, int sample, const std::vector<int> &cols, int &nanCells)
{
    for (size_t c = 0; c < cols.size(); ++c) {
        if (c)
            out += ',';
        if (cols[c] < 0) {
            out += '0';
            continue;
        }
        const float v = track.value(sample, cols[c]);
        nanCells += std::isnan(v) ? 1 : 0;
        appendFloat(out, v);
    }
}

void commit(const QByteArray &bytes, const QString &path)
{
    writeFileAtomically(path, bytes);
}

}  // namespace

QStringList writeLiveLinkFaceCsv(const Track &track, const QString &path)
{
    if (!(track.nominalRate() > 0))
        throw FileError(path, Text::tr("the track has no rate: Live Link Face timecodes need one"));
    QStringList warnings;
    const QStringList &channels = canonicalBlendShapeOrder();
    const std::vector<int> cols = sourceColumns(track, channels, warnings);
    const int fps = std::max(1, int(std::lround(track.nominalRate())));
    if (std::abs(fps - track.nominalRate()) > 1e-6)
        warnings << Text::tr("timecode rate %1 fps for a track at %2 Hz (timecodes count whole frames per second)")
                        .arg(fps)
                        .arg(track.nominalRate());
    QByteArray out = "Timecode,BlendShapeCount,";
    out.reserve(qsizetype(track.sampleCount()) * channels.size() * 12);
    appendHeader(out, channels);
    const double start = track.startTime();
    int nanCells = 0;
    for (int s = 0; s < track.sampleCount(); ++s) {
        out += formatTimecode(track.timeAt(s) - start, fps).toLatin1();
        if (!track.isValid(s)) {
            out += ",0\n";
            continue;
        }
        out += ',' + QByteArray::number(int(channels.size())) + ',';
        appendValues(out, track, s, cols, nanCells);
        out += '\n';
    }
    if (nanCells)
        warnings << Text::tr("%1 NaN values in valid samples written as empty cells").arg(nanCells);
    commit(out, path);
    return warnings;
}

QStringList writePaperCsv(const Track &track, const QString &path)
{
    QStringList warnings;
    const QStringList &channels = vocab::arkitLiveLinkOrder();
    const std::vector<int> cols = sourceColumns(track, channels, warnings);
    QByteArray out;
    out.reserve(qsizetype(track.sampleCount()) * channels.size() * 12);
    appendHeader(out, channels);
    int nanCells = 0;
    for (int s = 0; s < track.sampleCount(); ++s) {
        appendValues(out, track, s, cols, nanCells);
        out += '\n';
    }
    if (track.invalidCount())
        warnings << Text::tr("%1 invalid samples written with their values (the paper's layout cannot mark them)").arg(track.invalidCount());
    if (nanCells)
        warnings << Text::tr("%1 NaN values written as empty cells").arg(nanCells);
    commit(out, path);
    return warnings;
}

}  // namespace aubs
