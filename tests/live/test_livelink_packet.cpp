// The packet parser against well-formed packets, every truncation of them and hostile ones.

#include "core/live/livelink_packet.h"
#include "live_test_support.h"

#include <QTest>
#include <QtEndian>
#include <cmath>

using namespace aubs;
using namespace aubs::live;
using aubs::test::phonePacket;

class TestLiveLinkPacket : public QObject {
    Q_OBJECT
private slots:
    void fullAndHeaderOnlyPacketsRoundTrip()
    {
        const Packet p = phonePacket(123456, QStringLiteral("Masums_iPhone"));  // a 13-byte name
        const QByteArray full = encodePacket(p);
        QCOMPARE(full.size(), 319);  // 306 + name length (docs/live.md)
        const ParseResult r = parsePacket(full);
        QVERIFY2(r.packet, qPrintable(r.reason));
        QCOMPARE(r.packet->deviceId, p.deviceId);
        QCOMPARE(r.packet->subject, p.subject);
        QCOMPARE(r.packet->time.frame, 123456);
        QCOMPARE(r.packet->time.subframe, 0.25f);
        QCOMPARE(r.packet->time.rate(), 60.0);
        QVERIFY(r.packet->hasValues);
        QVERIFY(r.packet->values == p.values);
        Packet h = p;
        h.hasValues = false;
        const QByteArray header = encodePacket(h);
        QCOMPARE(header.size(), 74);
        const ParseResult rh = parsePacket(header);
        QVERIFY(rh.packet);
        QVERIFY(!rh.packet->hasValues);
        QCOMPARE(rh.packet->subject, p.subject);
    }

    void valuesAreBigEndianInUnrealOrder()
    {
        Packet p = phonePacket(1);
        p.values.fill(0.0f);
        p.values[size_t(packetChannelOrder().indexOf(QStringLiteral("jawLeft")))] = 1.0f;
        const QByteArray b = encodePacket(p);
        // jawLeft is value 15 (EARFaceBlendShape), after 1 + 4 + 36 + 4 + 13 + 16 + 1 bytes.
        QCOMPARE(packetChannelOrder().indexOf(QStringLiteral("jawLeft")), 15);
        QCOMPARE(packetChannelOrder().indexOf(QStringLiteral("jawRight")), 16);
        QCOMPARE(packetChannelOrder().at(52), QStringLiteral("headYaw"));
        const qsizetype at = 1 + 4 + 36 + 4 + 13 + 16 + 1 + 15 * 4;
        QCOMPARE(qFromBigEndian<quint32>(b.constData() + at), 0x3f800000u);
        QCOMPARE(quint8(b[0]), quint8(6));
        QCOMPARE(qFromBigEndian<quint32>(b.constData() + 1), 36u);
    }

    // Every prefix of a full packet is refused (or, cut right after the frame time, is the
    // header-only packet it then is), and none is read past its end (ASan in CI).
    void everyTruncationIsRefused()
    {
        const QByteArray full = encodePacket(phonePacket(7));
        const qsizetype headerOnly = full.size() - 1 - 4 * kValueCount;
        for (qsizetype n = 0; n < full.size(); ++n) {
            const QByteArray cut(full.constData(), n);  // its own allocation: ASan sees any overread
            const ParseResult r = parsePacket(cut);
            if (n == headerOnly) {
                QVERIFY(r.packet && !r.packet->hasValues);
                continue;
            }
            QVERIFY2(!r.packet, qPrintable(QString::number(n)));
            QVERIFY(!r.reason.isEmpty());
            QVERIFY(r.error == PacketError::Empty || r.error == PacketError::Truncated || r.error == PacketError::Length);
        }
    }

    void hostilePacketsAreRefusedClearly_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<int>("error");
        QTest::addColumn<QString>("reason");
        const QByteArray good = encodePacket(phonePacket(7));
        QByteArray v = good;
        v[0] = 7;
        QTest::newRow("version 7") << v << int(PacketError::Version) << "packet version 7, expected 6";
        // What a MetaHuman Animator or other non-ARKit stream would give: not version 6.
        QTest::newRow("MetaHuman-style") << QByteArray("\x01\x00\x00\x00\x10StartStreaming..", 21) << int(PacketError::Version) << "MetaHuman";
        QByteArray huge = good;
        qToBigEndian<quint32>(0x80000000u, huge.data() + 1 + 4 + 36);
        QTest::newRow("name length 2^31") << huge << int(PacketError::Length) << "subject name length 2147483648 at byte 41 is past the end";
        QByteArray idLen = good;
        qToBigEndian<quint32>(0xffffffffu, idLen.data() + 1);
        QTest::newRow("id length -1") << idLen << int(PacketError::Length) << "device id length 4294967295";
        QByteArray count = good;
        count[1 + 4 + 36 + 4 + 13 + 16] = 52;
        QTest::newRow("52 values") << count << int(PacketError::Count) << "blend-shape count 52";
        QTest::newRow("trailing") << good + "x" << int(PacketError::Trailing) << "1 bytes after the values";
        QByteArray rate = encodePacket(phonePacket(7));
        qToBigEndian<quint32>(0u, rate.data() + 1 + 4 + 36 + 4 + 13 + 8);
        QTest::newRow("rate 0") << rate << int(PacketError::Rate) << "frame rate 0/1";
        QByteArray text = good;
        text[1 + 4] = char(0xff);
        QTest::newRow("not UTF-8") << text << int(PacketError::Text) << "device id at byte 5 is not UTF-8";
        QByteArray nan = good;
        qToBigEndian<quint32>(0x7fc00000u, nan.data() + good.size() - 4);
        QTest::newRow("NaN") << nan << int(PacketError::Value) << "value 60 (rightEyeRoll)";
        QTest::newRow("empty") << QByteArray() << int(PacketError::Empty) << "empty";
        QTest::newRow("text datagram") << QByteArray("hello\n") << int(PacketError::Version) << "version 104";
    }
    void hostilePacketsAreRefusedClearly()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(int, error);
        QFETCH(QString, reason);
        const ParseResult r = parsePacket(bytes);
        QVERIFY(!r.packet);
        QCOMPARE(int(r.error), error);
        QVERIFY2(r.reason.contains(reason), qPrintable(r.reason));
    }

    // A raw capture is packets back to back; packetLengthAt splits it (docs/live.md, "Raw
    // captures").
    void splitsConcatenatedPackets()
    {
        const QByteArray a = encodePacket(phonePacket(1));
        const QByteArray h = encodePacket(phonePacket(2, QStringLiteral("x"), false));
        const QByteArray b = encodePacket(phonePacket(3, QStringLiteral("another phone")));
        const QByteArray all = a + h + h + b + h;
        std::vector<qsizetype> lengths;
        for (qsizetype at = 0; at < all.size();) {
            const qsizetype n = packetLengthAt(all.constData() + at, all.size() - at);
            QVERIFY(n > 0);
            lengths.push_back(n);
            at += n;
        }
        QCOMPARE(lengths, (std::vector<qsizetype>{a.size(), h.size(), h.size(), b.size(), h.size()}));
        QCOMPARE(packetLengthAt(all.constData(), a.size() - 1), qsizetype(0));     // cut inside the values
        QCOMPARE(packetLengthAt("junk", 4), qsizetype(0));
        QByteArray bad = a;
        bad[1 + 4 + 36 + 4 + 13 + 16] = 1;  // neither a count of 61 nor a next packet
        QCOMPARE(packetLengthAt(bad.constData(), bad.size()), qsizetype(0));
    }
};

QTEST_GUILESS_MAIN(TestLiveLinkPacket)
#include "test_livelink_packet.moc"
