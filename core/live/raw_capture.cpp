#include "core/live/raw_capture.h"

#include "core/io/blendshape_columns.h"
#include "core/io/file_bytes.h"
#include "core/io/file_error.h"
#include "core/io/track_builder.h"
#include "core/live/frame_sequence.h"

#include <QCoreApplication>
#include <algorithm>
#include <numeric>

namespace aubs::live {

namespace {
// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::live)
};
}  // namespace

bool looksLikeRawCapture(const QByteArray &head)
{
    const qsizetype n = packetLengthAt(head.constData(), head.size());
    return n > 0 && parsePacket(head.constData(), n).packet.has_value();
}

RawCapture splitRawCapture(const QByteArray &bytes, const QString &path)
{
    if (bytes.isEmpty())
        throw FileError(path, Text::tr("empty capture: no packet"));
    RawCapture capture;
    QStringList keys;  // device id + name, the receiver's subject key
    for (qsizetype at = 0; at < bytes.size();) {
        const qsizetype n = packetLengthAt(bytes.constData() + at, bytes.size() - at);
        const ParseResult r = parsePacket(bytes.constData() + at, n > 0 ? n : bytes.size() - at);
        if (n == 0 || !r.packet)
            throw FileError(path, Text::tr("byte %1: not a Live Link Face packet (%2)")
                                      .arg(at)
                                      .arg(r.reason.isEmpty() ? Text::tr("no packet ends where the next could start") : r.reason));
        const QString key = r.packet->deviceId + QLatin1Char('\n') + r.packet->subject;
        qsizetype subject = keys.indexOf(key);
        if (subject < 0) {
            subject = keys.size();
            keys << key;
            capture.subjects << QStringLiteral("%1 (%2)").arg(r.packet->subject, r.packet->deviceId);
        }
        capture.packets.push_back(CapturedPacket{at, n, int(subject), r.packet->time, r.packet->hasValues});
        at += n;
    }
    return capture;
}

std::vector<qint64> replaySchedule(const RawCapture &capture)
{
    std::vector<double> origin(size_t(capture.subjects.size()), 0.0);
    std::vector<bool> started(origin.size(), false);
    std::vector<qint64> due;
    due.reserve(capture.packets.size());
    for (const CapturedPacket &p : capture.packets) {
        const size_t s = size_t(p.subject);
        if (!started[s]) {
            started[s] = true;
            origin[s] = p.time.seconds();
        }
        const qint64 own = qint64(std::llround((p.time.seconds() - origin[s]) * 1e9));
        due.push_back(std::max(own, due.empty() ? qint64(0) : due.back()));
    }
    return due;
}

Track parseRawCapture(const QByteArray &bytes, const QString &path, const ReadOptions &options)
{
    const RawCapture capture = splitRawCapture(bytes, path);
    const auto first = std::find_if(capture.packets.begin(), capture.packets.end(), [](const CapturedPacket &p) { return p.hasValues; });
    if (first == capture.packets.end())
        throw FileError(path, Text::tr("%1 packets, all header-only: no sample in the capture").arg(capture.packets.size()));
    const int subject = first->subject;

    // The chosen subject's full packets, in phone time order, one per frame.
    std::vector<const CapturedPacket *> mine;
    FrameSequence sequence;
    qint64 repeats = 0;
    for (const CapturedPacket &p : capture.packets) {
        if (p.subject != subject || !p.hasValues)
            continue;
        if (sequence.add(p.time.frame) == FrameSequence::Arrival::Repeat) {
            ++repeats;
            continue;
        }
        mine.push_back(&p);
    }
    // Past a restart (the phone's timecode passed midnight) the file's order is the time order.
    if (sequence.restarts() == 0)
        std::stable_sort(mine.begin(), mine.end(), [](const CapturedPacket *a, const CapturedPacket *b) { return a->time.seconds() < b->time.seconds(); });

    const QStringList &order = packetChannelOrder();
    const BlendShapeColumns columns = keepOnly(mapBlendShapeColumns(order, path), options.channels);
    checkAllocationFits(path, qint64(mine.size()), columns.channels.size());
    TrackBuilder builder(int(columns.channels.size()), qint64(mine.size()));
    double t0 = mine.front()->time.seconds(), previous = 0.0;
    for (const CapturedPacket *p : mine) {
        const Packet packet = *parsePacket(bytes.constData() + p->offset, p->length).packet;
        double t = packet.time.seconds() - t0;
        if (t < previous) {  // a restart: continue from the previous frame, one frame later
            t0 -= previous - t + 1.0 / packet.time.rate();
            t = packet.time.seconds() - t0;
        }
        previous = t;
        float *out = builder.appendRow(t, true);
        for (int i = 0; i < kValueCount; ++i)
            if (const int o = columns.outputOfInput[size_t(i)]; o >= 0)
                out[o] = packet.values[size_t(i)];
    }
    const double rate = options.rateOverrideHz > 0 ? options.rateOverrideHz : mine.front()->time.rate();
    builder.notes << Text::tr("raw Live Link Face capture: %1 packets (%2 header-only) from %3 subject(s)")
                         .arg(capture.packets.size())
                         .arg(std::count_if(capture.packets.begin(), capture.packets.end(), [](const CapturedPacket &p) { return !p.hasValues; }))
                         .arg(capture.subjects.size());
    builder.notes << Text::tr("subject %1 read; times from the phone's frame times at %2 fps").arg(capture.subjects[subject]).arg(mine.front()->time.rate());
    for (qsizetype i = 0; i < capture.subjects.size(); ++i)
        if (i != subject)
            builder.notes << Text::tr("subject %1 not read (one track per file: the first subject with values)").arg(capture.subjects[i]);
    builder.notes << Text::tr("frames: %1 lost, %2 repeated (dropped), %3 out of order (put in place), %4 restarts")
                         .arg(sequence.lost())
                         .arg(repeats)
                         .arg(sequence.reordered())
                         .arg(sequence.restarts());
    builder.notes << mappingNotes(columns);
    return builder.build(columns.channels, rate, TrackKind::BlendShapes, path, QStringLiteral("livelink-capture"));
}

}  // namespace aubs::live
