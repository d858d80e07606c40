// The video panel shows the frame for clock time minus the video's offset, decoded on its worker
// thread; checked through the number each test frame carries, read back from the widget's pixels.
#include "core/project/project.h"
#include "video_fixture.h"
#include "widgets/session/session.h"
#include "widgets/video/display_frame_cache.h"
#include "widgets/video/video_widget.h"
#include "widgets/video/video_worker.h"

#include <QTemporaryDir>
#include <QTest>
#include <memory>

using namespace aubs;

namespace {

cv::Mat toMat(const QImage &image)
{
    const QImage rgb = image.convertToFormat(QImage::Format_BGR888);
    return cv::Mat(rgb.height(), rgb.width(), CV_8UC3, const_cast<uchar *>(rgb.bits()), size_t(rgb.bytesPerLine())).clone();
}

// A video panel (320x240) on a numbered test video at 30 fps.
struct NumberedPanel {
    QTemporaryDir dir;
    Session session;
    std::unique_ptr<VideoWidget> widget;
    bool open(const QString &name, const char fourcc[4], int frames)
    {
        const QString path = dir.filePath(name);
        if (!test::writeNumberedVideo(path, fourcc, frames, 30.0, {320, 240}))
            return false;
        session.addTrack(readRecordingTrack(path));
        widget = std::make_unique<VideoWidget>(session);
        widget->resize(320, 240);
        widget->show();
        return QTest::qWaitForWindowExposed(widget.get());
    }
};

}  // namespace

class TestVideoWidget : public QObject {
    Q_OBJECT
private slots:
    void showsTheFrameOfTheClock()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("numbered.mkv");
        QVERIFY(test::writeNumberedVideo(path, "H264", 120, 30.0, {320, 240}));
        Session session;
        RecordingTrack video = readRecordingTrack(path);
        video.offsetSeconds = 1.0;
        session.addTrack(video);
        VideoWidget widget(session);
        widget.resize(320, 240);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));

        session.clock()->setTime(1.5);  // 0.5 s into the video: frame 15
        QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled(), 5000);
        QCOMPARE(widget.shownFrame(), 15);
        QCOMPARE(test::frameNumber(toMat(widget.image())), 15);
        const QImage first = widget.grab().toImage();

        session.clock()->setTime(3.9);  // frame 87 (2.9 s)
        QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled(), 5000);
        QCOMPARE(widget.shownFrame(), 87);
        QCOMPARE(test::frameNumber(toMat(widget.image())), 87);
        QVERIFY(widget.grab().toImage() != first);  // the frame on screen changed

        // A new offset moves the video under the clock.
        session.setTrackOffset(0, 0.0);
        QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled(), 5000);
        QCOMPARE(widget.shownFrame(), 117);

        session.setTrackOffset(0, 3.0);  // clock 3.9 s is 0.9 s into the video
        QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled(), 5000);
        QCOMPARE(widget.shownFrame(), 27);
    }

    void fastScrubEndsOnTheLastRequest()
    {
        NumberedPanel panel;
        QVERIFY(panel.open("scrub.mp4", "mp4v", 300));
        Session &session = panel.session;
        VideoWidget &widget = *panel.widget;
        for (int i = 0; i < 200; ++i)
            session.clock()->setTime(9.9 * ((i * 37) % 200) / 200.0);
        session.clock()->setTime(6.0);
        QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled(), 5000);
        QCOMPARE(widget.shownFrame(), 180);
        QCOMPARE(test::frameNumber(toMat(widget.image())), 180);
    }

    // Between requests the worker fills its frame cache around the cursor; frames served from it
    // are the exact frames (their numbers in pixels), forward and back, without decoding again.
    void cachedFramesAreTheExactFrames()
    {
        NumberedPanel panel;
        QVERIFY(panel.open("cached.mp4", "avc1", 120));
        Session &session = panel.session;
        VideoWidget &widget = *panel.widget;
        session.clock()->setTime(40 / 30.0);
        QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled() && widget.worker()->cacheStats().complete, 20000);
        const VideoWorker::CacheStats filled = widget.worker()->cacheStats();
        QCOMPARE(filled.frames, 120);  // 120 frames of 320x240 fit the budget: the whole video
        QVERIFY(filled.bytes <= filled.byteLimit);
        for (int frame : {41, 47, 90, 119, 39, 3, 0, 64}) {
            session.clock()->setTime(frame / 30.0);
            QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled(), 5000);
            QCOMPARE(widget.shownFrame(), frame);
            QCOMPARE(test::frameNumber(toMat(widget.image())), frame);
        }
        const VideoWorker::CacheStats after = widget.worker()->cacheStats();
        QCOMPARE(after.misses, filled.misses);  // every one of them came from the cache
        QCOMPARE(after.hits, filled.hits + 8);
    }

    // The cache holds no more than its budget and refills after a resize.
    void cacheStaysWithinItsBudget()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("budget.mkv");
        QVERIFY(test::writeNumberedVideo(path, "H264", 90, 30.0, {320, 240}));
        // A budget that holds a part of the video, as a real one holds a part of a long take.
        VideoWorker worker(path, 150 * 1024);
        QList<int> shown;
        connect(&worker, &VideoWorker::frameReady, this, [&](const QImage &image, int index) {
            shown << index;
            QCOMPARE(test::frameNumber(toMat(image)), index);
        });
        worker.start();
        worker.request(45 / 30.0, {320, 240});
        QTRY_VERIFY_WITH_TIMEOUT(worker.cacheStats().complete, 20000);
        VideoWorker::CacheStats c = worker.cacheStats();
        QVERIFY2(c.frames >= 5 && c.frames < 60, qPrintable(QString::number(c.frames)));
        QVERIFY(c.bytes <= c.byteLimit);
        worker.request(47 / 30.0, {320, 240});  // two frames on: in the span kept ahead
        QTRY_COMPARE_WITH_TIMEOUT(shown.size(), 2, 5000);
        QCOMPARE(shown.last(), 47);
        QCOMPARE(worker.cacheStats().misses, 1);
        worker.request(80 / 30.0, {160, 120});  // far away and at another size: decoded, then refilled
        QTRY_VERIFY_WITH_TIMEOUT(shown.size() == 3 && worker.cacheStats().complete, 20000);
        QCOMPARE(shown.last(), 80);
        c = worker.cacheStats();
        QCOMPARE(c.misses, 2);
        QVERIFY(c.bytes <= c.byteLimit);
    }

    // A frame that takes a long decode is first answered with the nearest cached frame, marked as a
    // stand-in, then exactly.
    void aLongDecodeShowsTheNearestFrameFirst()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("long_gop.mp4");
        QVERIFY(test::writeNumberedVideo(path, "avc1", 90, 30.0, {320, 240}));  // one GOP (x264: 250)
        VideoWorker worker(path, 60 * 1024);  // a few frames around the cursor (a 320x240 frame: ~5 kB)
        struct Shown {
            int index;
            bool exact;
        };
        QList<Shown> shown;
        connect(&worker, &VideoWorker::frameReady, this, [&](const QImage &image, int index, double, qint64, bool exact) {
            shown.append({index, exact});
            QCOMPARE(test::frameNumber(toMat(image)), index);  // a stand-in is a real frame too
        });
        worker.start();
        worker.request(45 / 30.0, {320, 240});
        QTRY_VERIFY_WITH_TIMEOUT(worker.cacheStats().complete, 20000);
        // Fewer than 30 frames held: two thirds of them ahead of 45 end before frame 65.
        const int held = worker.cacheStats().frames;
        QVERIFY2(held >= 3 && held < 30, qPrintable(QString::number(held)));
        shown.clear();
        worker.request(75 / 30.0, {320, 240});  // beyond the cached span, within a second of it
        QTRY_VERIFY_WITH_TIMEOUT(!shown.isEmpty() && shown.last().exact, 10000);
        QCOMPARE(shown.size(), 2);
        QVERIFY(!shown.first().exact);  // nearer to 75 than the 45 on screen
        QVERIFY2(shown.first().index > 45 && shown.first().index < 75, qPrintable(QString::number(shown.first().index)));
        QCOMPARE(shown.last().index, 75);
    }

    // The cache fills ahead of the cursor first, then behind it from the far end, each stretch in
    // ascending order so the decoder reads forward through it (a stretch behind costs one seek).
    // Filling nearest first on both sides in rings was measured and is slower to the same frames
    // in long GOPs: every ring behind seeks and decodes from the same keyframe again.
    void cacheFillsAheadThenBehind()
    {
        DisplayFrameCache cache(1ll << 30);
        cache.setDisplaySize({32, 18});
        cache.setCursor(200);
        QImage image(32, 18, QImage::Format_BGR888);
        image.fill(Qt::gray);
        QList<int> order;
        for (int next; (next = cache.nextToFill(400)) >= 0 && order.size() <= 400;) {
            order << next;
            cache.insert({image, next, next / 30.0});
        }
        QList<int> expected;
        for (int i = 200; i < 400; ++i)
            expected << i;
        for (int i = 0; i < 200; ++i)
            expected << i;
        QCOMPARE(order, expected);
    }

    void outsideTheVideoShowsNoFrame()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("short.avi");
        QVERIFY(test::writeNumberedVideo(path, "MJPG", 30, 30.0, {160, 120}));
        Session session;
        RecordingTrack video = readRecordingTrack(path);
        video.offsetSeconds = 2.0;
        session.addTrack(video);
        ChannelMatrix values = ChannelMatrix::Zero(300, 1);
        RecordingTrack data;
        data.name = "data";
        data.role = TrackRole::GroundTruth;
        data.track = std::make_shared<const Track>(QStringList{"jawOpen"}, values, regularTimestamps(300, 60.0), 60.0);
        session.addTrack(data);
        VideoWidget widget(session);
        widget.resize(160, 120);
        widget.show();
        session.clock()->setTime(0.5);
        QCOMPARE(widget.wantedFrame(), -1);
        QVERIFY(widget.isSettled());
        session.clock()->setTime(2.5);
        QCOMPARE(widget.wantedFrame(), 15);
        QTRY_VERIFY_WITH_TIMEOUT(widget.isSettled(), 5000);
        session.clock()->setTime(4.0);
        QCOMPARE(widget.wantedFrame(), -1);
    }
};

QTEST_MAIN(TestVideoWidget)
#include "test_video_widget.moc"
