#include "core/io/format.h"
#include "core/io/livelinkface_reader.h"
#include "core/model/vocabulary.h"
#include "io_test_support.h"
#include "test_support.h"

#include <QTest>
#include <cmath>

using namespace aubs;
using aubs::test::expectFileError;
using aubs::test::writeFile;

namespace {

// A Live Link Face header with the 61 channels and given count spelling.
QByteArray header(const char *count = "BlendShapeCount")
{
    QByteArray h = "Timecode," + QByteArray(count);
    for (const QString &n : vocab::arkitLiveLinkOrder() + vocab::rotationChannels())
        h += ',' + vocab::liveLinkName(n).toUtf8();
    return h + '\n';
}

QByteArray row(const QByteArray &tc, float value)
{
    QByteArray r = tc + ",61";
    for (int i = 0; i < 61; ++i)
        r += ',' + QByteArray::number(value + i * 0.001f);
    return r + '\n';
}

}  // namespace

class TestLiveLinkFaceReader : public QObject {
    Q_OBJECT
private slots:
    void readsReal60fpsCapture()
    {
        const QString path = aubs::test::dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv"));
        QCOMPARE(detectFormat(path), Format::LiveLinkFace);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 328);
        QCOMPARE(t.channelCount(), 61);
        QCOMPARE(t.kind(), TrackKind::BlendShapes);
        QCOMPARE(t.channelNames().first(), QStringLiteral("eyeBlinkLeft"));
        QCOMPARE(t.channelNames().last(), QStringLiteral("rightEyeRoll"));
        QCOMPARE(t.nominalRate(), 60.0);
        QCOMPARE(t.invalidCount(), 0);
        // 00:32:09:07.867 to 00:32:14:35.066 at 60 fps: 5 s + (35.066 - 7.867) / 60.
        QVERIFY(std::abs(t.endTime() - (5.0 + (35.066 - 7.867) / 60.0)) < 1e-9);
        QCOMPARE(t.startTime(), 0.0);
        QVERIFY(t.source().notes.contains(QStringLiteral("inferred")));
        QCOMPARE(t.value(0, 0), 0.0491091609f);
    }

    void reads30SamplesOn60fpsTimecode_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("rows");
        QTest::addColumn<double>("span");
        QTest::newRow("alex_rom_3") << "alex_rom_3.csv" << 4030 << (2 * 60 + 14 + (54.561 - 31.652) / 60.0);
        QTest::newRow("S07-001") << "S07-001.csv" << 2028 << (60 + 8 + (24.614 - 47.169) / 60.0);
    }
    void reads30SamplesOn60fpsTimecode()
    {
        QFETCH(QString, file);
        QFETCH(int, rows);
        QFETCH(double, span);
        const Track t = readTrack(aubs::test::dataPath(QStringLiteral("real/livelinkface/") + file));
        QCOMPARE(t.sampleCount(), rows);
        QCOMPARE(t.nominalRate(), 30.0);
        QVERIFY2(std::abs(t.endTime() - span) < 0.02, qPrintable(QString::number(t.endTime())));
        QVERIFY(std::abs(t.timeAt(1) - t.timeAt(0) - 2.0 / 60) < 0.001);
        QVERIFY(t.source().notes.contains(QStringLiteral("step 2 timecode frames")));
        // The real files have zero head rotation in every row (SOURCES.md).
        const int yaw = t.channelIndex(QStringLiteral("headYaw"));
        QVERIFY(yaw >= 0);
        QCOMPARE(t.values().col(yaw).cwiseAbs().maxCoeff(), 0.0f);
    }

    void takeJsonGivesTheRate()
    {
        QTemporaryDir dir;
        // Frames 0..29 at 30 fps; without take.json 29 as the largest frame would infer 30 too,
        // so use frames that alone would suggest 30 while take.json says 60.
        QByteArray csv = header() + row("01:00:00:00.000", 0.1f) + row("01:00:00:01.000", 0.2f) + row("01:00:00:02.000", 0.3f);
        const QString path = writeFile(dir, QStringLiteral("cap.csv"), csv);
        QCOMPARE(readTrack(path).nominalRate(), 24.0);  // inferred: largest frame 2 -> 24 fps
        writeFile(dir, QStringLiteral("take.json"), R"({"fps": 60, "frames": 3})");
        const Track t = readTrack(path);
        QCOMPARE(t.nominalRate(), 60.0);
        QCOMPARE(t.timeAt(2), 2.0 / 60.0);
        QVERIFY(t.source().notes.contains(QStringLiteral("take.json")));
        writeFile(dir, QStringLiteral("take.json"), R"({"frames": 3})");
        QVERIFY(expectFileError([&] { readTrack(path); }, dir.filePath(QStringLiteral("take.json")), 0, 0, QStringLiteral("fps")));
    }

    void countZeroRowsAreInvalidNotDropped()
    {
        QTemporaryDir dir;
        const QByteArray csv = header("BlendshapeCount") + row("10:00:00:00.000", 0.1f) + "10:00:00:01.000,0\n" +
                               row("10:00:00:02.000", 0.3f) + "10:00:00:03.000,61,0.5,,0.5\n" + row("10:00:00:59.000", 0.3f);
        const QString path = writeFile(dir, QStringLiteral("lost.csv"), csv);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 5);
        QCOMPARE(t.invalidCount(), 2);
        QVERIFY(!t.isValid(1));
        QVERIFY(std::isnan(t.value(1, 0)));
        QVERIFY(!t.isValid(3));
        QCOMPARE(t.value(3, 0), 0.5f);
        QVERIFY(std::isnan(t.value(3, 1)));
        QVERIFY(std::isnan(t.value(3, 60)));
        QCOMPARE(t.timeAt(1), 1.0 / 60.0);
        QCOMPARE(t.invalidSpans().size(), size_t(2));
    }

    void wrapsPastMidnight()
    {
        QTemporaryDir dir;
        const QByteArray csv = header() + row("23:59:59:58.000", 0.1f) + row("23:59:59:59.000", 0.1f) +
                               row("00:00:00:00.000", 0.1f) + row("00:00:00:01.000", 0.1f);
        const Track t = readTrack(writeFile(dir, QStringLiteral("night.csv"), csv));
        QCOMPARE(t.sampleCount(), 4);
        QVERIFY(std::abs(t.timeAt(3) - 3.0 / 60) < 1e-9);
        QVERIFY(t.source().notes.contains(QStringLiteral("midnight")));
    }

    void readsPaperDatetimeLayoutWithIndexColumn()
    {
        QTemporaryDir dir;
        QByteArray csv = "," + header();
        for (int i = 0; i < 120; ++i) {
            const double s = i / 60.0;
            QByteArray tc = "2023-05-04 12:00:" + QByteArray::number(int(s)).rightJustified(2, '0') + '.' +
                            QByteArray::number(int(std::lround((s - int(s)) * 1e6))).rightJustified(6, '0');
            csv += QByteArray::number(i) + ',' + row(tc, 0.2f);
        }
        const QString path = writeFile(dir, QStringLiteral("paper.csv"), csv);
        QCOMPARE(detectFormat(path), Format::LiveLinkFace);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), 120);
        QCOMPARE(t.channelCount(), 61);
        QCOMPARE(t.nominalRate(), 60.0);
        QVERIFY(std::abs(t.endTime() - 119 / 60.0) < 1e-6);
        QVERIFY(t.source().notes.contains(QStringLiteral("index column")));
    }

    // ReadOptions::channels: the rows are read only up to the last column asked for; values,
    // timestamps and the validity of count-0 rows are those of a full read.
    void readsOnlyTheChannelsAskedFor()
    {
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("take.csv"),
                                       header() + row("10:00:00:00.000", 0.1f) + "10:00:00:01.000,0\n" +
                                           row("10:00:00:02.000", 0.2f) + "10:00:00:03.000,61,0.5,0.5\n");
        const Track full = readTrack(path);
        ReadOptions only;
        only.channels = {QStringLiteral("jawOpen"), QStringLiteral("eyeBlinkLeft")};
        const Track t = readTrack(path, Format::Unknown, only);
        QCOMPARE(t.channelNames(), QStringList({QStringLiteral("eyeBlinkLeft"), QStringLiteral("jawOpen")}));
        QCOMPARE(t.timestamps(), full.timestamps());
        QCOMPARE(t.invalidCount(), 2);  // the count-0 row, and the short row lacking jawOpen
        QVERIFY(!t.isValid(1));
        QVERIFY(!t.isValid(3));
        for (int i : {0, 2})
            for (const QString &c : t.channelNames())
                QCOMPARE(t.value(i, t.channelIndex(c)), full.value(i, full.channelIndex(c)));
        QCOMPARE(t.value(3, 0), 0.5f);
        QVERIFY(std::isnan(t.value(3, 1)));
        QVERIFY(t.source().notes.contains(QStringLiteral("only the channels asked for")));
        // The columns that are not read are not checked either (what makes the read fast).
        const QString rest = writeFile(dir, QStringLiteral("rest.csv"), header() + "10:00:00:00.000,61,0.1" + QByteArray(",x").repeated(60) + '\n');
        QVERIFY(expectFileError([&] { readTrack(rest); }, rest, 2, 4, QStringLiteral("EyeLookDownLeft")));
        QCOMPARE(readTrack(rest, Format::Unknown, ReadOptions{0.0, 0.5, {QStringLiteral("eyeBlinkLeft")}}).value(0, 0), 0.1f);
    }

    void reportsBadCells()
    {
        QTemporaryDir dir;
        const QString bad = writeFile(dir, QStringLiteral("bad.csv"), header() + row("10:00:00:00.000", 0.1f) + "10:00:00:xx.000,61,0.1\n");
        QVERIFY(expectFileError([&] { readTrack(bad); }, bad, 3, 1, QStringLiteral("timecode")));
        const QString count = writeFile(dir, QStringLiteral("count.csv"), header() + "10:00:00:00.000,six,0.1\n");
        QVERIFY(expectFileError([&] { readTrack(count); }, count, 2, 2, QStringLiteral("whole number")));
        const QString back = writeFile(dir, QStringLiteral("back.csv"), header() + row("10:00:00:05.000", 0.1f) + row("10:00:00:01.000", 0.1f));
        QVERIFY(expectFileError([&] { readTrack(back); }, back, 3, 1, QStringLiteral("earlier")));
        const QString inf = writeFile(dir, QStringLiteral("inf.csv"), header() + "10:00:00:00.000,61,0.1,inf\n");
        QVERIFY(expectFileError([&] { readTrack(inf); }, inf, 2, 4, QStringLiteral("EyeLookDownLeft")));
    }
};

QTEST_GUILESS_MAIN(TestLiveLinkFaceReader)
#include "test_livelinkface_reader.moc"
