// Raw captures (datagrams back to back): split, paced and read as a track, equal to the CSV
// they were made from (tools/live/make_capture.py on a real capture).

#include "core/io/format.h"
#include "core/live/raw_capture.h"
#include "io/io_test_support.h"
#include "live_test_support.h"
#include "test_support.h"

#include <QTest>
#include <QtEndian>
#include <cmath>

using namespace aubs;
using namespace aubs::live;
using aubs::test::phonePacket;

class TestRawCapture : public QObject {
    Q_OBJECT
private slots:
    void readsACaptureLikeTheCsvItCameFrom()
    {
        const QString path = aubs::test::dataPath(QStringLiteral("live/MySlate_3.udp"));
        QCOMPARE(detectFormat(path), Format::LiveLinkCapture);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 180);
        QCOMPARE(t.channelCount(), 61);
        QCOMPARE(t.nominalRate(), 60.0);
        QCOMPARE(t.source().format, QStringLiteral("livelink-capture"));
        QVERIFY(t.source().notes.contains(QStringLiteral("Jason_Millers_iPhone")));
        // The CSV's first 180 rows: same values to the bit, same times (sub-frames are float32
        // in the packet: within 1e-7 frame).
        const Track csv = readTrack(aubs::test::dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv")));
        for (const QString &c : csv.channelNames()) {
            const int a = t.channelIndex(c), b = csv.channelIndex(c);
            QVERIFY2(a >= 0, qPrintable(c));
            for (int i = 0; i < 180; ++i)
                QCOMPARE(t.value(i, a), csv.value(i, b));
        }
        for (int i = 0; i < 180; ++i)
            QVERIFY(std::abs(t.timeAt(i) - csv.timeAt(i)) < 1e-6);
    }

    void splitsSchedulesAndSortsAPacketStream()
    {
        QByteArray bytes = encodePacket(phonePacket(100, QStringLiteral("A"), false));
        for (int f : {100, 101, 103, 102, 103})
            bytes += encodePacket(phonePacket(f, QStringLiteral("A")));
        bytes += encodePacket(phonePacket(7, QStringLiteral("B")));
        const RawCapture c = splitRawCapture(bytes, QStringLiteral("c.udp"));
        QCOMPARE(c.packets.size(), size_t(7));
        QCOMPARE(c.subjects.size(), 2);
        const std::vector<qint64> due = replaySchedule(c);
        QVERIFY(std::abs(due[2] - 16666667) <= 1);  // 1/60 s
        QVERIFY(std::abs(due[3] - 50000000) <= 1);  // 3/60 s
        QCOMPARE(due[4], due[3]);  // the late 102 goes right after 103, as it came
        QCOMPARE(due[6], due[5]);  // B's first packet: its own time 0, never before the previous
        const QString path = aubs::test::writeFile(m_dir, QStringLiteral("c.udp"), bytes);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 4);  // 100..103 once each
        for (int i = 0; i < 4; ++i)
            QVERIFY(std::abs(t.timeAt(i) - i / 60.0) < 1e-9);
        QCOMPARE(t.value(2, 0), phonePacket(102).values[0]);
        QVERIFY(t.source().notes.contains(QStringLiteral("1 repeated (dropped), 1 out of order")));
        QVERIFY(t.source().notes.contains(QStringLiteral("not read")));
    }

    void refusesBrokenCapturesWithTheByteOffset_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("reason");
        const QByteArray a = encodePacket(phonePacket(1));
        QTest::newRow("cut in the last packet") << a + a.left(200) << "byte 319: not a Live Link Face packet";
        QByteArray v = a;
        v[0] = 7;
        QTest::newRow("version 7 after one") << a + v << "packet version 7";
        QTest::newRow("only header-only") << encodePacket(phonePacket(1, QStringLiteral("A"), false)) << "all header-only";
        QByteArray huge = a;
        qToBigEndian<quint32>(0x80000000u, huge.data() + 1 + 4 + 36);
        QTest::newRow("name length 2^31") << a + huge << "byte 319";
    }
    void refusesBrokenCapturesWithTheByteOffset()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, reason);
        const QString path = aubs::test::writeFile(m_dir, QStringLiteral("bad.udp"), bytes);
        QVERIFY(aubs::test::expectFileError([&] { (void)parseRawCapture(bytes, path); }, path, 0, 0, reason));
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestRawCapture)
#include "test_raw_capture.moc"
