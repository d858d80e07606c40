// FrameDecoder: frame-accurate random access in every container the studio supports, checked
// against the number each frame carries, and on the real face videos.
#include "core/io/file_error.h"
#include "core/video/frame_decoder.h"
#include "core/video/keyframe_index.h"
#include "test_support.h"
#include "video_fixture.h"

#include <QTemporaryDir>
#include <QTest>
#include <numeric>

using namespace aubs;

namespace {

// A 160x120 numbered H.264 video at 30 fps, one GOP per 250 frames (x264's default through
// OpenCV); empty when this FFmpeg cannot write H.264.
QString longGopVideo(const QTemporaryDir &dir, int frames)
{
    const QString path = dir.filePath(QStringLiteral("long_gop_%1.mp4").arg(frames));
    return test::writeNumberedVideo(path, "avc1", frames, 30.0, {160, 120}) ? path : QString();
}

}  // namespace

class TestFrameDecoder : public QObject {
    Q_OBJECT
private slots:
    void randomAccess_data()
    {
        QTest::addColumn<QString>("extension");
        QTest::addColumn<QString>("fourcc");
        QTest::addColumn<bool>("keyframes");  // seeks planned with the keyframe index, or without
        const std::pair<const char *, const char *> formats[] = {
            {"mp4 (MPEG-4 part 2)", "mp4 mp4v"}, {"mp4 (H.264)", "mp4 avc1"}, {"mkv (H.264)", "mkv H264"},
            {"avi (MJPEG)", "avi MJPG"},         {"avi (Xvid)", "avi XVID"},  {"wmv (WMV2)", "wmv WMV2"},
            {"mov (MPEG-4 part 2)", "mov mp4v"}};
        for (const auto &[name, format] : formats)
            for (bool keyframes : {false, true}) {
                const QStringList parts = QString(format).split(' ');
                QTest::newRow(qPrintable(QString(name) + (keyframes ? ", keyframe index" : ""))) << parts[0] << parts[1] << keyframes;
            }
    }

    void randomAccess()
    {
        QFETCH(QString, extension);
        QFETCH(QString, fourcc);
        QFETCH(bool, keyframes);
        QTemporaryDir dir;
        const QString path = dir.filePath("numbered." + extension);
        constexpr int kFrames = 150;
        constexpr double kFps = 30.0;
        if (!test::writeNumberedVideo(path, fourcc.toLatin1().constData(), kFrames, kFps, {320, 240}))
            AUBS_SKIP_UNLESS_CI(qPrintable("this FFmpeg cannot write " + fourcc));
        FrameDecoder decoder(path, 4);
        if (keyframes) {
            decoder.setKeyframes(scanKeyframes(path));
            QVERIFY(decoder.hasKeyframes());
        }
        QCOMPARE(decoder.info().width, 320);
        QVERIFY(std::abs(decoder.info().fps - kFps) < 0.01);
        QVERIFY2(std::abs(decoder.info().frameCount - kFrames) <= 1, qPrintable(QString::number(decoder.info().frameCount)));
        // Backwards, far jumps, neighbours and the ends: every answer must carry its own number.
        for (int i : {75, 10, 149, 0, 120, 121, 122, 60, 59, 1, 100, 148, 3}) {
            const DecodedFrame f = decoder.frame(i);
            QVERIFY2(f.isValid(), qPrintable(QString("frame %1").arg(i)));
            QCOMPARE(f.index, i);
            QCOMPARE(test::frameNumber(f.bgr), i);
            QVERIFY(std::abs(f.timestamp - i / kFps) < 0.5 / kFps);
        }
        // By time: the frame shown at t is the last one starting at or before t.
        QCOMPARE(test::frameNumber(decoder.frameAt(2.0).bgr), 60);
        QCOMPARE(test::frameNumber(decoder.frameAt(2.0 - 1e-3).bgr), 59);
        QCOMPARE(test::frameNumber(decoder.frameAt(99.0).bgr), kFrames - 1);
        QCOMPARE(test::frameNumber(decoder.frameAt(-1.0).bgr), 0);
    }

    void playbackReadsForwardWithoutSeeking()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("forward.mp4");
        QVERIFY(test::writeNumberedVideo(path, "mp4v", 60, 30.0, {160, 120}));
        FrameDecoder decoder(path, 4);
        for (int i = 0; i < 60; ++i)
            QCOMPARE(test::frameNumber(decoder.frame(i).bgr), i);
        QCOMPARE(decoder.stats().seeks, 0);
        QCOMPARE(decoder.stats().decodedFrames, 60);
        decoder.frame(58);  // in the cache: no decoding
        QCOMPARE(decoder.stats().decodedFrames, 60);
        QVERIFY(decoder.stats().cacheHits >= 1);
    }

    void keyframeIndexFromPackets()
    {
        QTemporaryDir dir;
        // Every MJPEG frame is a keyframe; x264 (FFmpeg's defaults through OpenCV) starts a GOP
        // every 250 frames.
        const QString mjpeg = dir.filePath("intra.avi");
        QVERIFY(test::writeNumberedVideo(mjpeg, "MJPG", 40, 30.0, {160, 120}));
        std::vector<int> all(40);
        std::iota(all.begin(), all.end(), 0);
        QCOMPARE(scanKeyframes(mjpeg), all);
        const QString h264 = longGopVideo(dir, 300);
        if (h264.isEmpty())
            AUBS_SKIP_UNLESS_CI("this FFmpeg cannot write H.264");
        const std::vector<int> keys = scanKeyframes(h264);
        QVERIFY2(keys.size() >= 2 && keys.size() < 10, qPrintable(QString::number(keys.size())));
        QCOMPARE(keys.front(), 0);
        QVERIFY(std::is_sorted(keys.begin(), keys.end()));
        // The index is right when decoding from a keyframe needs nothing before it: a seek that
        // lands on the second keyframe returns the frames after it without backing off.
        FrameDecoder decoder(h264, 2);
        decoder.setKeyframes(keys);
        const int second = keys[1];
        QCOMPARE(test::frameNumber(decoder.frame(second + 20).bgr), second + 20);
        QCOMPARE(decoder.stats().seeks, 1);
        QCOMPARE(decoder.stats().decodedFrames, 5);  // after the 16 OpenCV's seek decodes (not counted)
        std::atomic<bool> cancel = true;
        QVERIFY(scanKeyframes(h264, &cancel).empty());
        QVERIFY(scanKeyframes(dir.filePath("absent.mp4")).empty());
    }

    void seeksArePlannedByCost()
    {
        QTemporaryDir dir;
        const QString path = longGopVideo(dir, 300);
        if (path.isEmpty())
            AUBS_SKIP_UNLESS_CI("this FFmpeg cannot write H.264");
        FrameDecoder decoder(path, 2);
        decoder.setKeyframes({0, 250});
        QVERIFY(decoder.leadsTo(100, 100));
        QVERIFY(decoder.leadsTo(100, 200));   // same GOP: reading on beats decoding 200 frames from 0
        QVERIFY(!decoder.leadsTo(200, 100));  // behind
        QVERIFY(!decoder.leadsTo(100, 290));  // 190 frames on, or 41 from the keyframe at 250
        QVERIFY(decoder.leadsTo(240, 260));   // 20 on; a seek to 260 would start from 0 (OpenCV's lead)
        QCOMPARE(decoder.framesToDecode(20), 21);
        QCOMPARE(test::frameNumber(decoder.frame(20).bgr), 20);
        QCOMPARE(decoder.framesToDecode(20), 0);     // cached
        QCOMPARE(decoder.framesToDecode(200), 180);  // reading on
        QCOMPARE(decoder.framesToDecode(280), 31);   // a seek to the keyframe at 250
    }

    void aDecodeIsGivenUpBetweenFrames()
    {
        QTemporaryDir dir;
        const QString path = longGopVideo(dir, 200);
        if (path.isEmpty())
            AUBS_SKIP_UNLESS_CI("this FFmpeg cannot write H.264");
        FrameDecoder decoder(path, 2);
        decoder.setKeyframes(scanKeyframes(path));
        int asked = 0, otherTargets = 0;
        const DecodedFrame given = decoder.frame(180, [&](int target) {
            otherTargets += target != 180;
            return ++asked > 10;
        });
        QVERIFY(!given.isValid());
        QCOMPARE(otherTargets, 0);
        QCOMPARE(decoder.stats().decodedFrames, 10);  // after the seek's 16, not the 164 to the target
        // The decoder goes on from where it stopped: the next frame comes exact.
        QCOMPARE(test::frameNumber(decoder.frame(100).bgr), 100);
        QCOMPARE(test::frameNumber(decoder.frame(30).bgr), 30);
    }

    void realVideos_data()
    {
        QTest::addColumn<QString>("relative");
        QTest::addColumn<int>("frames");
        QTest::addColumn<double>("fps");
        QTest::newRow("WolfgangLanger_Pexels") << "video/WolfgangLanger_Pexels.mp4" << 472 << 23.976;
        QTest::newRow("single_face") << "video/single_face.mp4" << 72 << 30.0;
    }

    void realVideos()
    {
        QFETCH(QString, relative);
        QFETCH(int, frames);
        QFETCH(double, fps);
        QString path = test::dataPath("real/" + relative);
        if (!QFileInfo::exists(path))
            path = test::sharedPath("data/real/" + relative);
        if (path.isEmpty())
            AUBS_SKIP_UNLESS_CI("the real videos are neither in tests/data/real nor in ../shared");
        FrameDecoder decoder(path, 2);
        QCOMPARE(decoder.info().frameCount, frames);
        QVERIFY(std::abs(decoder.info().fps - fps) < 0.01);
        // A seek must give the same pixels as decoding forward from the start.
        FrameDecoder reference(path, 2);
        cv::Mat expected;
        const int target = frames * 2 / 3;
        for (int i = 0; i <= target; ++i)
            expected = reference.frame(i).bgr;
        const DecodedFrame sought = decoder.frame(target);
        QCOMPARE(sought.index, target);
        QCOMPARE(cv::norm(sought.bgr, expected, cv::NORM_INF), 0.0);
        QCOMPARE(decoder.frame(frames - 1).index, frames - 1);
        QCOMPARE(decoder.frame(0).index, 0);
    }

    void badFilesNameTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("not-a-video.mp4");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is text, not a video");
        f.close();
        try {
            FrameDecoder decoder(path);
            QFAIL("no error");
        } catch (const FileError &e) {
            QVERIFY(e.toString().contains("not-a-video.mp4"));
        }
        QVERIFY_THROWS_EXCEPTION(FileError, FrameDecoder(dir.filePath("absent.mkv")));
    }
};

QTEST_GUILESS_MAIN(TestFrameDecoder)
#include "test_frame_decoder.moc"
