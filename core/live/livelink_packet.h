#pragma once
// The packets of Live Link Face's network stream (ARKit mode, UDP; docs/live.md has the layout):
// version 6, big-endian, a full packet carrying 61 values and a header-only packet announcing
// the subject. Parsing never trusts a length: a datagram that is not exactly one well-formed
// packet is refused with the reason, and nothing is read past its end.

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <array>
#include <cstdint>
#include <optional>

namespace aubs::live {

constexpr int kPacketVersion = 6;
constexpr int kValueCount = 61;  // 52 blend shapes, then head, left eye, right eye yaw/pitch/roll

// The channel of each value in a packet, canonical names: Unreal's EARFaceBlendShape order,
// which is Apple's documentation order (JawLeft before JawRight), not the CSV's.
const QStringList &packetChannelOrder();

// The phone's time of a sample (Unreal's FQualifiedFrameTime): frame number and sub-frame at a
// rate of numerator / denominator frames per second.
struct FrameTime {
    qint32 frame = 0;
    float subframe = 0.0f;
    qint32 rateNumerator = 60;
    qint32 rateDenominator = 1;
    double rate() const { return double(rateNumerator) / rateDenominator; }
    double seconds() const { return (double(frame) + subframe) / rate(); }
};

struct Packet {
    QString deviceId;  // the phone's UUID
    QString subject;   // the phone's name, as set in the app
    FrameTime time;
    bool hasValues = false;  // false: a header-only packet
    std::array<float, kValueCount> values{};
};

// Why a datagram was refused; one counter per reason in the receiver.
enum class PacketError {
    None,
    Empty,
    Version,    // not 6: another version, or a MetaHuman Animator packet (not ARKit mode)
    Truncated,  // shorter than its fields
    Length,     // a string length negative or past the end of the datagram
    Text,       // a device id or name that is not UTF-8
    Rate,       // a frame rate that is not positive
    Count,      // a blend-shape count other than 61
    Value,      // a value that is not a finite number
    Trailing,   // bytes after the last field
};
constexpr int kPacketErrorCount = int(PacketError::Trailing) + 1;
QString packetErrorName(PacketError e);  // untranslated key, for counters and JSON

struct ParseResult {
    std::optional<Packet> packet;
    PacketError error = PacketError::None;
    QString reason;  // translated, with the offending value and byte offset
};

// Parses one datagram; never reads outside [data, data + size).
ParseResult parsePacket(const char *data, qsizetype size);
inline ParseResult parsePacket(const QByteArray &d) { return parsePacket(d.constData(), d.size()); }

// The byte length of the packet that starts at data within a concatenation of packets (a raw
// capture), or 0 when no well-formed packet starts there. The layout has no packet length, so
// it is found from the fields: the two strings' lengths, the frame time, then either the count
// byte 61 and 61 floats (a full packet) or the next packet's version byte 6 or the end of the
// data (a header-only packet). 6 and 61 differ, so the split is unambiguous.
qsizetype packetLengthAt(const char *data, qsizetype size);

// The bytes of a packet (for sending captures and for tests).
QByteArray encodePacket(const Packet &p);

}  // namespace aubs::live
