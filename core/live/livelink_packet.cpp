#include "core/live/livelink_packet.h"

#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <QStringDecoder>
#include <QtEndian>
#include <cmath>
#include <cstring>

namespace aubs::live {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::live)
};

// Sequential big-endian reads that stop at the end instead of reading past it.
class Reader {
public:
    Reader(const char *data, qsizetype size) : m_data(data), m_size(size) {}
    qsizetype offset() const { return m_pos; }
    qsizetype left() const { return m_size - m_pos; }
    bool has(qsizetype n) const { return n >= 0 && n <= left(); }
    quint8 u8() { return quint8(m_data[m_pos++]); }
    quint32 u32()
    {
        const quint32 v = qFromBigEndian<quint32>(m_data + m_pos);
        m_pos += 4;
        return v;
    }
    float f32()
    {
        const quint32 bits = u32();
        float f;
        std::memcpy(&f, &bits, 4);
        return f;
    }
    const char *take(qsizetype n)
    {
        const char *p = m_data + m_pos;
        m_pos += n;
        return p;
    }

private:
    const char *m_data;
    qsizetype m_size;
    qsizetype m_pos = 0;
};

constexpr qsizetype kFrameTimeBytes = 16;
constexpr qsizetype kValuesBytes = 1 + 4 * kValueCount;

ParseResult refuse(PacketError e, QString reason) { return ParseResult{std::nullopt, e, std::move(reason)}; }

// A length-prefixed UTF-8 string; false with the error set when it does not fit or decode.
bool readString(Reader &r, const char *what, QString &out, ParseResult &fail)
{
    if (!r.has(4)) {
        fail = refuse(PacketError::Truncated, Text::tr("datagram ends at byte %1 inside the length of the %2").arg(r.offset()).arg(QLatin1String(what)));
        return false;
    }
    const qsizetype at = r.offset();
    const quint32 length = r.u32();
    if (length > quint32(r.left())) {
        fail = refuse(PacketError::Length, Text::tr("%1 length %2 at byte %3 is past the end of the datagram (%4 bytes left)")
                                               .arg(QLatin1String(what))
                                               .arg(length)
                                               .arg(at)
                                               .arg(r.left()));
        return false;
    }
    QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    out = utf8(QByteArrayView(r.take(qsizetype(length)), qsizetype(length)));
    if (utf8.hasError()) {
        fail = refuse(PacketError::Text, Text::tr("%1 at byte %2 is not UTF-8").arg(QLatin1String(what)).arg(at + 4));
        return false;
    }
    return true;
}

// The offset just past the frame time of the packet at data, or 0 when the header does not fit.
qsizetype headerEnd(const char *data, qsizetype size)
{
    Reader r(data, size);
    if (!r.has(1) || r.u8() != kPacketVersion)
        return 0;
    for (int i = 0; i < 2; ++i) {
        if (!r.has(4))
            return 0;
        const quint32 length = r.u32();
        if (length > quint32(r.left()))
            return 0;
        r.take(qsizetype(length));
    }
    return r.has(kFrameTimeBytes) ? r.offset() + kFrameTimeBytes : 0;
}

}  // namespace

const QStringList &packetChannelOrder()
{
    static const QStringList list = vocab::arkitAppleOrder() + vocab::rotationChannels();
    return list;
}

QString packetErrorName(PacketError e)
{
    static const char *const names[kPacketErrorCount] = {"none", "empty", "version", "truncated", "length",
                                                         "text", "rate",  "count",   "value",  "trailing"};
    return QLatin1String(names[int(e)]);
}

ParseResult parsePacket(const char *data, qsizetype size)
{
    if (size <= 0)
        return refuse(PacketError::Empty, Text::tr("empty datagram"));
    Reader r(data, size);
    const quint8 version = r.u8();
    if (version != kPacketVersion)
        return refuse(PacketError::Version, Text::tr("packet version %1, expected %2 (Live Link Face in ARKit mode; MetaHuman "
                                               "Animator streams and other versions are not read)")
                                                .arg(version)
                                                .arg(kPacketVersion));
    Packet p;
    ParseResult fail;
    if (!readString(r, "device id", p.deviceId, fail) || !readString(r, "subject name", p.subject, fail))
        return fail;
    if (!r.has(kFrameTimeBytes))
        return refuse(PacketError::Truncated, Text::tr("datagram ends at byte %1 inside the frame time (%2 bytes)").arg(size).arg(kFrameTimeBytes));
    p.time.frame = qint32(r.u32());
    p.time.subframe = r.f32();
    p.time.rateNumerator = qint32(r.u32());
    p.time.rateDenominator = qint32(r.u32());
    if (p.time.rateNumerator <= 0 || p.time.rateDenominator <= 0)
        return refuse(PacketError::Rate, Text::tr("frame rate %1/%2 is not a positive rate").arg(p.time.rateNumerator).arg(p.time.rateDenominator));
    if (r.left() == 0)
        return ParseResult{std::move(p), PacketError::None, {}};  // header-only
    const quint8 count = r.u8();
    if (count != kValueCount)
        return refuse(PacketError::Count, Text::tr("blend-shape count %1 at byte %2, expected %3").arg(count).arg(r.offset() - 1).arg(kValueCount));
    if (!r.has(4 * kValueCount))
        return refuse(PacketError::Truncated, Text::tr("datagram of %1 bytes ends inside the %2 values (needs %3)")
                                                  .arg(size)
                                                  .arg(kValueCount)
                                                  .arg(r.offset() + 4 * kValueCount));
    for (int i = 0; i < kValueCount; ++i) {
        p.values[size_t(i)] = r.f32();
        if (!std::isfinite(p.values[size_t(i)]))
            return refuse(PacketError::Value, Text::tr("value %1 (%2) is not a finite number").arg(i).arg(packetChannelOrder()[i]));
    }
    if (r.left() != 0)
        return refuse(PacketError::Trailing, Text::tr("%1 bytes after the values (a packet ends at byte %2)").arg(r.left()).arg(r.offset()));
    p.hasValues = true;
    return ParseResult{std::move(p), PacketError::None, {}};
}

qsizetype packetLengthAt(const char *data, qsizetype size)
{
    const qsizetype end = headerEnd(data, size);
    if (end == 0)
        return 0;
    if (end == size || quint8(data[end]) == kPacketVersion)
        return end;
    if (quint8(data[end]) == kValueCount && size - end >= kValuesBytes)
        return end + kValuesBytes;
    return 0;
}

QByteArray encodePacket(const Packet &p)
{
    QByteArray out;
    const auto u32 = [&](quint32 v) {
        char b[4];
        qToBigEndian(v, b);
        out.append(b, 4);
    };
    const auto f32 = [&](float f) {
        quint32 bits;
        std::memcpy(&bits, &f, 4);
        u32(bits);
    };
    out.append(char(kPacketVersion));
    for (const QString &s : {p.deviceId, p.subject}) {
        const QByteArray u = s.toUtf8();
        u32(quint32(u.size()));
        out.append(u);
    }
    u32(quint32(p.time.frame));
    f32(p.time.subframe);
    u32(quint32(p.time.rateNumerator));
    u32(quint32(p.time.rateDenominator));
    if (p.hasValues) {
        out.append(char(kValueCount));
        for (float v : p.values)
            f32(v);
    }
    return out;
}

}  // namespace aubs::live
