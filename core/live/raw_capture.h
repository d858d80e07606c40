#pragma once
// Raw captures of the stream: the datagrams' payloads back to back, as `nc -ul 11111 >
// capture.udp` writes them (no lengths, no times). packetLengthAt() splits them again (the rule
// is in livelink_packet.h and docs/live.md); the phone's frame times give the pace.

#include "core/io/read_options.h"
#include "core/live/livelink_packet.h"
#include "core/model/track.h"

#include <QByteArray>
#include <QString>
#include <vector>

namespace aubs::live {

struct CapturedPacket {
    qsizetype offset = 0;  // in the file
    qsizetype length = 0;
    int subject = 0;       // index into RawCapture::subjects
    FrameTime time;
    bool hasValues = false;
};

struct RawCapture {
    QStringList subjects;  // "name (device id)", in order of appearance
    std::vector<CapturedPacket> packets;
};

// True when the bytes start with one well-formed packet (format detection).
bool looksLikeRawCapture(const QByteArray &head);

// Splits a capture. Throws FileError naming path and the byte offset of the first bytes that
// are not a well-formed packet (with the parser's reason), and for an empty file.
RawCapture splitRawCapture(const QByteArray &bytes, const QString &path);

// When each packet is due, in ns after the first, at the phone's pace: its frame time since its
// subject's first packet, never before the previous packet (the file's order is kept, so
// reordering in the capture is replayed as it happened).
std::vector<qint64> replaySchedule(const RawCapture &capture);

// The first subject with values as a blend-shape track: one sample per frame, sorted by the
// phone's frame time (repeats dropped, reordered packets put in place, both in the notes),
// times since its first frame, rate from the packets; the other subjects are listed in notes.
Track parseRawCapture(const QByteArray &bytes, const QString &path, const ReadOptions &options = {});

}  // namespace aubs::live
