// The webcam path of a take with the stand-in this machine allows: no /dev/video* and no
// v4l2loopback module here (docs/live.md), so a real video file read through the same
// cv::VideoCapture interface, paced at its rate; frames stamped on the host clock.

#include "core/io/file_error.h"
#include "core/io/video_probe.h"
#include "core/live/host_clock.h"
#include "core/live/webcam_recorder.h"
#include "test_support.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;
using namespace aubs::live;

class TestWebcamRecorder : public QObject {
    Q_OBJECT
private slots:
    void recordsEveryFrameWithItsHostTime()
    {
        const QString source = aubs::test::dataPath(QStringLiteral("real/video/single_face.mp4"));  // 72 frames, 30 fps
        QTemporaryDir tmp;
        const qint64 before = hostClockNs();
        WebcamRecorder rec(source, tmp.path());
        rec.start();
        QVERIFY(QTest::qWaitFor([&] { return !rec.message().isEmpty(); }, 60000));  // the stand-in ends
        const QString message = rec.stop();
        const qint64 after = hostClockNs();
        QVERIFY2(message.contains(QStringLiteral("ended after 72 frames")), qPrintable(message));
        QCOMPARE(rec.frames(), 72);
        const VideoInfo v = probeVideo(rec.videoPath());
        QCOMPARE(v.frameCount, 72);
        QCOMPARE(v.width, 640);
        QCOMPARE(v.fps, 30.0);
        QFile stamps(rec.timestampsPath());
        QVERIFY(stamps.open(QIODevice::ReadOnly));
        QCOMPARE(stamps.readLine(), QByteArray("frame,host_ns\n"));
        qint64 previous = before;
        int n = 0;
        while (!stamps.atEnd()) {
            const QList<QByteArray> f = stamps.readLine().trimmed().split(',');
            QCOMPARE(f.size(), qsizetype(2));
            QCOMPARE(f[0].toInt(), n++);
            const qint64 ns = f[1].toLongLong();
            QVERIFY(ns >= previous && ns <= after);
            previous = ns;
        }
        QCOMPARE(n, 72);
    }

    void aMissingCameraIsReported()
    {
        QTemporaryDir tmp;
        QVERIFY_THROWS_EXCEPTION(FileError, WebcamRecorder(QStringLiteral("/dev/video-none"), tmp.path()));
        try {
            WebcamRecorder(QStringLiteral("/dev/video-none"), tmp.path());
        } catch (const FileError &e) {
            QVERIFY2(e.toString().contains(QStringLiteral("cannot open the camera")), qPrintable(e.toString()));
        }
    }
};

QTEST_GUILESS_MAIN(TestWebcamRecorder)
#include "test_webcam_recorder.moc"
