// `aubs live send` and `aubs live record` as a user runs them: a capture made from a real
// Live Link Face CSV replayed over loopback and recorded as a take that reopens with the same
// values and the phone's timecodes; bad input exits 2 with the reason.

#include "cli_support.h"
#include "core/io/format.h"
#include "core/project/project.h"
#include "core/live/take_writer.h"
#include "io/io_test_support.h"
#include "test_support.h"

#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QUdpSocket>
#include <cmath>

using namespace aubs;
using aubs::test::runAubs;

namespace {

QStringList firstFields(const QString &csv, int rows)
{
    QFile f(csv);
    f.open(QIODevice::ReadOnly);
    QStringList out;
    f.readLine();  // header
    while (out.size() < rows && !f.atEnd())
        out << QString::fromLatin1(f.readLine()).section(QLatin1Char(','), 0, 0);
    return out;
}

}  // namespace

class TestCliLive : public QObject {
    Q_OBJECT
private slots:
    void aReplayedCaptureIsRecordedAsTheSameTake()
    {
        QTemporaryDir tmp;
        const QString out = tmp.filePath(QStringLiteral("take"));
        QProcess recorder;
        recorder.start(QStringLiteral(AUBS_CLI), {QStringLiteral("live"), QStringLiteral("record"), QStringLiteral("--address"),
                                                  QStringLiteral("127.0.0.1"), QStringLiteral("--port"), QStringLiteral("0"),
                                                  QStringLiteral("--duration"), QStringLiteral("8"), QStringLiteral("--out"), out,
                                                  QStringLiteral("--camera"), aubs::test::dataPath(QStringLiteral("real/video/single_face.mp4"))});
        QByteArray err;
        QRegularExpressionMatch m;
        QVERIFY(QTest::qWaitFor([&] {
            recorder.waitForReadyRead(100);
            err += recorder.readAllStandardError();
            m = QRegularExpression(QStringLiteral("listening on 127.0.0.1 port (\\d+)")).match(QString::fromUtf8(err));
            return m.hasMatch() || recorder.state() == QProcess::NotRunning;
        }, 60000));
        QVERIFY2(m.hasMatch(), err.constData());
        const QString capture = aubs::test::dataPath(QStringLiteral("live/MySlate_3.udp"));
        const auto sent = runAubs({QStringLiteral("live"), QStringLiteral("send"), capture, QStringLiteral("--to"),
                                   QStringLiteral("127.0.0.1:") + m.captured(1)});
        QVERIFY2(sent.exitCode == 0, sent.err.constData());
        QVERIFY2(sent.err.contains("184 packets sent"), sent.err.constData());  // 180 full + 4 header-only (one a second)
        QVERIFY(recorder.waitForFinished(60000));
        err += recorder.readAllStandardError();
        const QByteArray summary = recorder.readAllStandardOutput();
        QVERIFY2(recorder.exitCode() == 0, (err + summary).constData());
        QVERIFY2(summary.contains("180 frames, 0 lost, 0 repeated, 0 out of order"), summary.constData());

        const QString subjectDir = QDir(out).filePath(QStringLiteral("Jason_Millers_iPhone"));
        QVERIFY(!live::takeInProgress(subjectDir));
        const QString csv = live::takeCsvPath(subjectDir);
        const Track take = readTrack(csv);
        const Track original = readTrack(capture);
        QCOMPARE(take.sampleCount(), 180);
        QCOMPARE(take.nominalRate(), 60.0);
        for (const QString &c : original.channelNames())
            for (int i = 0; i < 180; ++i)
                QCOMPARE(take.value(i, take.channelIndex(c)), original.value(i, original.channelIndex(c)));
        // The phone's timecodes, as the app wrote them in the CSV the capture was made from.
        const QString real = aubs::test::dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv"));
        QCOMPARE(firstFields(csv, 180), firstFields(real, 180));
        // Row times are the host clock of arrival (frame_log.csv): increasing, one per row.
        QVERIFY(take.source().notes.contains(QStringLiteral("host clock")));
        for (int i = 1; i < 180; ++i)
            QVERIFY(take.timeAt(i) >= take.timeAt(i - 1));
        // The take's project: the phone's take and the camera's video (the stand-in file, 72
        // frames), aligned on the host clock.
        QVERIFY2(summary.contains("camera: 72 frames"), summary.constData());
        const LoadedProject project = loadProject(QDir(out).filePath(QStringLiteral("take.aubs")));
        QCOMPARE(project.missing.size(), size_t(0));
        QCOMPARE(project.project.recording.tracks.size(), size_t(2));
        QCOMPARE(project.project.recording.tracks[0].role, TrackRole::GroundTruth);
        QCOMPARE(project.project.recording.tracks[0].track->sampleCount(), 180);
        const RecordingTrack &video = project.project.recording.tracks[1];
        QCOMPARE(video.role, TrackRole::Video);
        QCOMPARE(video.video->frameCount, 72);
        QVERIFY(std::isfinite(video.offsetSeconds));
        QVERIFY(video.offsetSeconds < 0);  // the camera ran before the first packet came
        // The capture itself opens like any file.
        const auto inspect = runAubs({QStringLiteral("inspect"), capture});
        QVERIFY2(inspect.exitCode == 0, inspect.err.constData());
        QVERIFY2(inspect.out.contains("livelink-capture"), inspect.out.constData());
    }

    void badInputExitsTwoWithTheReason_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("reason");
        const QString capture = aubs::test::dataPath(QStringLiteral("live/MySlate_3.udp"));
        const QString csv = aubs::test::dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv"));
        QTest::newRow("send: no such file") << QStringList{QStringLiteral("send"), QStringLiteral("/nonexistent.udp")} << "nonexistent.udp";
        QTest::newRow("send: not a capture") << QStringList{QStringLiteral("send"), csv} << "byte 0: not a Live Link Face packet";
        QTest::newRow("send: bad --to") << QStringList{QStringLiteral("send"), capture, QStringLiteral("--to"), QStringLiteral("nowhere")} << "HOST:PORT";
        QTest::newRow("send: port 70000") << QStringList{QStringLiteral("send"), capture, QStringLiteral("--to"), QStringLiteral("127.0.0.1:70000")} << "0 to 65535";
        QTest::newRow("record: no --out") << QStringList{QStringLiteral("record"), QStringLiteral("--duration"), QStringLiteral("1")} << "--out";
        QTest::newRow("record: duration inf") << QStringList{QStringLiteral("record"), QStringLiteral("--duration"), QStringLiteral("inf"), QStringLiteral("--out"), QStringLiteral("x")} << "expected a number in (0, 86400]";
        QTest::newRow("record: duration -1") << QStringList{QStringLiteral("record"), QStringLiteral("--duration"), QStringLiteral("-1"), QStringLiteral("--out"), QStringLiteral("x")} << "expected a number in (0, 86400]";
        QTest::newRow("record: no camera") << QStringList{QStringLiteral("record"), QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--duration"), QStringLiteral("1"), QStringLiteral("--out"), QDir::tempPath() + QStringLiteral("/aubs-no-camera-take"), QStringLiteral("--camera"), QStringLiteral("/dev/video-none")} << "cannot open the camera";
        QTest::newRow("unknown action") << QStringList{QStringLiteral("play")} << "expected 'send' or 'record'";
    }
    void badInputExitsTwoWithTheReason()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, reason);
        const auto r = runAubs(QStringList{QStringLiteral("live")} + args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(reason), r.err.constData());
    }

    void recordRefusesAPortInUseAndAnExistingTake()
    {
        QUdpSocket holder;
        QVERIFY(holder.bind(QHostAddress::LocalHost, 0));
        QTemporaryDir tmp;
        const auto inUse = runAubs({QStringLiteral("live"), QStringLiteral("record"), QStringLiteral("--address"), QStringLiteral("127.0.0.1"),
                                    QStringLiteral("--port"), QString::number(holder.localPort()), QStringLiteral("--duration"),
                                    QStringLiteral("1"), QStringLiteral("--out"), tmp.filePath(QStringLiteral("t"))});
        QCOMPARE(inUse.exitCode, 2);
        QVERIFY2(inUse.err.contains("cannot listen"), inUse.err.constData());
        QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("t"))));
        aubs::test::writeFile(tmp, QStringLiteral("keep.txt"), "a user's file");
        const auto existing = runAubs({QStringLiteral("live"), QStringLiteral("record"), QStringLiteral("--address"), QStringLiteral("127.0.0.1"),
                                       QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--duration"), QStringLiteral("1"),
                                       QStringLiteral("--out"), tmp.path()});
        QCOMPARE(existing.exitCode, 2);
        QVERIFY2(existing.err.contains("not empty"), existing.err.constData());
        // Nothing arrives: exit 2, no take folder left behind.
        const auto silent = runAubs({QStringLiteral("live"), QStringLiteral("record"), QStringLiteral("--address"), QStringLiteral("127.0.0.1"),
                                     QStringLiteral("--port"), QStringLiteral("0"), QStringLiteral("--duration"), QStringLiteral("0.5"),
                                     QStringLiteral("--out"), tmp.filePath(QStringLiteral("empty"))});
        QCOMPARE(silent.exitCode, 2);
        QVERIFY2(silent.err.contains("nothing recorded"), silent.err.constData());
        QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("empty"))));
    }
};

QTEST_GUILESS_MAIN(TestCliLive)
#include "test_cli_live.moc"
