#include "core/io/format.h"
#include "core/io/livelinkface_reader.h"
#include "core/model/vocabulary.h"
#include "io_test_support.h"
#include "test_support.h"

#include <QDir>
#include <QFile>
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
        // Frames 0..2: alone they suggest 24 fps, take.json says 60 (as the app writes it:
        // videoTargetFrameRate, no fps).
        QByteArray csv = header() + row("01:00:00:00.000", 0.1f) + row("01:00:00:01.000", 0.2f) + row("01:00:00:02.000", 0.3f);
        const QString path = writeFile(dir, QStringLiteral("cap.csv"), csv);
        QCOMPARE(readTrack(path).nominalRate(), 24.0);  // inferred: largest frame 2 -> 24 fps
        writeFile(dir, QStringLiteral("take.json"), R"({"videoTargetFrameRate": 60, "frames": 3})");
        const Track t = readTrack(path);
        QCOMPARE(t.nominalRate(), 60.0);
        QCOMPARE(t.timeAt(2), 2.0 / 60.0);
        QVERIFY(t.source().notes.contains(QStringLiteral("take.json")));
    }

    // A sidecar never makes a readable capture unreadable: whatever take.json or frame_log.csv
    // hold, the CSV reads as without them, and the notes say what was ignored and why.
    void unusableSidecarsAreIgnoredWithANote_data()
    {
        QTest::addColumn<QByteArray>("takeJson");
        QTest::addColumn<QByteArray>("frameLog");
        QTest::addColumn<QString>("note");
        QTest::newRow("no rate (an older app)") << QByteArray(R"({"frames": 3})") << QByteArray() << "no positive 'videoTargetFrameRate'";
        QTest::newRow("fps, not the app's field") << QByteArray(R"({"fps": 60})") << QByteArray() << "no positive 'videoTargetFrameRate'";
        QTest::newRow("rate below the frame numbers") << QByteArray(R"({"videoTargetFrameRate": 2})") << QByteArray() << "has no frame number 2";
        QTest::newRow("negative rate") << QByteArray(R"({"videoTargetFrameRate": -60})") << QByteArray() << "no positive";
        QTest::newRow("not JSON") << QByteArray("{\"videoTarget") << QByteArray() << "take.json ignored";
        QTest::newRow("a JSON array") << QByteArray("[60]") << QByteArray() << "take.json ignored";
        QTest::newRow("frame log: fewer B lines") << QByteArray() << QByteArray("B,0,100,1000,x,0\nB,1,200,1000,x,0\n") << "2 blend-shape lines for 3 rows";
        QTest::newRow("frame log: index gap") << QByteArray() << QByteArray("B,0,100,1000,x,0\nB,2,200,1000,x,0\n") << "expected blend-shape row index 1";
        QTest::newRow("frame log: time back") << QByteArray() << QByteArray("B,0,100,1000,x,0\nB,1,50,1000,x,0\n") << "earlier";
        QTest::newRow("frame log: zero timescale") << QByteArray() << QByteArray("B,0,100,0,x,0\n") << "timescale";
        QTest::newRow("frame log: text") << QByteArray() << QByteArray("B,zero,100,1000,x,0\n") << "whole number (index)";
        QTest::newRow("frame log: short line") << QByteArray() << QByteArray("B,0\n") << "at least 4 fields";
        QTest::newRow("frame log: binary") << QByteArray() << QByteArray("B,0,\0\0\0", 7) << "frame_log.csv ignored";
    }
    void unusableSidecarsAreIgnoredWithANote()
    {
        QFETCH(QByteArray, takeJson);
        QFETCH(QByteArray, frameLog);
        QFETCH(QString, note);
        QTemporaryDir dir;
        const QString path = writeFile(dir, QStringLiteral("cap.csv"),
                                       header() + row("01:00:00:00.000", 0.1f) + row("01:00:00:01.000", 0.2f) + row("01:00:00:02.000", 0.3f));
        const Track plain = readTrack(path);
        if (!takeJson.isEmpty())
            writeFile(dir, QStringLiteral("take.json"), takeJson);
        if (!frameLog.isEmpty())
            writeFile(dir, QStringLiteral("frame_log.csv"), frameLog);
        const Track t = readTrack(path);
        QCOMPARE(t.timestamps(), plain.timestamps());
        QCOMPARE(t.nominalRate(), plain.nominalRate());
        QCOMPARE(t.value(2, 0), plain.value(2, 0));
        QVERIFY2(t.source().notes.contains(note), qPrintable(t.source().notes));
    }

    // Take folders in the app's layout (tests/data/live/NOTICE.md): 1.3.2 without a frame log,
    // 1.4.2 with one whose host clock (59.94 Hz) gives the row times instead of the timecode.
    void readsTakeFoldersOfTheApp()
    {
        const Track old = readTrack(aubs::test::dataPath(QStringLiteral("live/takes/app_1.3.2_MySlate_3/MySlate_3_iPhone.csv")));
        QCOMPARE(old.sampleCount(), 40);
        QCOMPARE(old.nominalRate(), 60.0);
        QVERIFY(old.source().notes.contains(QStringLiteral("timecode rate 60 fps from")));
        QVERIFY(std::abs(old.timeAt(1) - (8.868 - 7.867) / 60.0) < 1e-9);
        const Track t = readTrack(aubs::test::dataPath(QStringLiteral("live/takes/app_1.4.2_MySlate_3/MySlate_3_iPhone.csv")));
        QCOMPARE(t.sampleCount(), 40);
        QCOMPARE(t.nominalRate(), 60.0);
        QVERIFY(t.source().notes.contains(QStringLiteral("host clock")));
        QCOMPARE(t.timeAt(39), 39 * 0.016683333);
        QCOMPARE(t.values(), old.values());
        QCOMPARE(t.value(0, 0), 0.0491091609f);
    }

    // The real captures of ../shared in a folder as the app leaves them (take.json, frame_log.csv
    // beside the CSV): every one reads, with the take's rate and the log's times.
    void readsRealCapturesInAnAppTakeFolder_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("MySlate_3") << "MySlate_3_Jason_Millers_iPhone.csv";
        QTest::newRow("alex_rom_3") << "alex_rom_3.csv";
        QTest::newRow("S07-001") << "S07-001.csv";
    }
    void readsRealCapturesInAnAppTakeFolder()
    {
        QFETCH(QString, file);
        AUBS_REQUIRE_SHARED(shared, "data/real/livelinkface");
        const QString real = QDir(shared).filePath(file);
        const Track alone = readTrack(real);
        QTemporaryDir dir;
        const QString path = dir.filePath(file);
        QVERIFY(QFile::copy(real, path));
        writeFile(dir, QStringLiteral("take.json"), R"J({"version": 1, "appVersion": "v1.4.2 (build 134)", "videoTargetFrameRate": 60})J");
        QByteArray log;
        for (int i = 0; i < alone.sampleCount(); ++i)
            log += "B," + QByteArray::number(i) + ',' + QByteArray::number(qint64(1000000000) + qint64(std::llround(alone.timeAt(i) * 1e9))) +
                   ",1000000000,00:00:00:00.000,0\n";
        writeFile(dir, QStringLiteral("frame_log.csv"), log);
        const Track t = readTrack(path);
        QCOMPARE(t.sampleCount(), alone.sampleCount());
        QCOMPARE(t.nominalRate(), alone.nominalRate());
        QVERIFY(t.source().notes.contains(QStringLiteral("host clock")));
        for (int i = 0; i < t.sampleCount(); ++i)
            QVERIFY(std::abs(t.timeAt(i) - alone.timeAt(i)) < 1e-9);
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
