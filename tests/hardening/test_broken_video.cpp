// A video with broken frames keeps playing past them: a real video is written with OpenCV's
// FFmpeg writer, bytes in the middle of the file are overwritten with garbage (what a damaged
// download or a failing disk leaves), and the frame decoder is asked for every frame in order, as
// playback does. Frames after the damage must come back with their own picture (each frame
// carries its number as black/white blocks), and the video must keep its length. Without the
// decoder's skipping of broken packets (core/video/frame_decoder.cpp), playback of these files
// stopped at frame 48 (mp4) and 70 (avi) and the video was cut to that length.

#include "test_support.h"
#include "../video/video_fixture.h"
#include "core/video/frame_decoder.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <cstdlib>

using namespace aubs;

class TestBrokenVideo : public QObject {
    Q_OBJECT

private slots:
    void playsPastBrokenFrames_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("fourcc");
        QTest::newRow("MPEG-4 in mp4") << "broken.mp4" << "mp4v";
        QTest::newRow("Motion JPEG in avi") << "broken.avi" << "MJPG";
    }
    void playsPastBrokenFrames()
    {
        QFETCH(QString, file);
        QFETCH(QString, fourcc);
        constexpr int kFrames = 120;
        QTemporaryDir dir;
        const QString path = dir.filePath(file);
        const QByteArray cc = fourcc.toLatin1();
        if (!test::writeNumberedVideo(path, cc.constData(), kFrames, 30.0, cv::Size(320, 96)))
            AUBS_SKIP_UNLESS_CI("this machine's FFmpeg cannot write the codec");
        {
            // 1.5 kB of garbage at 40% and at 60% of the file: the middle of the stream's data.
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QRandomGenerator random(7);
            for (double at : {0.4, 0.6}) {
                QByteArray garbage(1536, Qt::Uninitialized);
                for (char &c : garbage)
                    c = char(random.bounded(256));
                QVERIFY(f.seek(qint64(f.size() * at)));
                QCOMPARE(f.write(garbage), garbage.size());
            }
        }
        FrameDecoder decoder(path);
        QCOMPARE(decoder.info().frameCount, kFrames);
        // Playback asks for every frame in turn. A frame counts as near when its picture is within
        // kSlack frames of the one asked for: inside a damaged MPEG-4 group of pictures the decoder
        // conceals the damage until the next keyframe, and FFmpeg's AVI demuxer, reading on
        // sequentially, numbers the chunks after a damaged one by count, so those frames come a
        // couple of frames late until the next seek (which uses the index and is exact again).
        constexpr int kSlack = 3;
        int shown = 0, near = 0, lastRight = -1;
        for (int i = 0; i < kFrames; ++i) {
            const DecodedFrame f = decoder.frame(i);
            if (!f.isValid())
                continue;
            ++shown;
            const int number = test::frameNumber(f.bgr);
            near += std::abs(number - i) <= kSlack ? 1 : 0;
            lastRight = number == i ? i : lastRight;
        }
        qInfo("%s: %d of %d frames shown, %d near the one asked for, the last right one %d", qPrintable(file), shown,
              kFrames, near, lastRight);
        QCOMPARE(shown, kFrames);
        QVERIFY2(lastRight >= kFrames - kSlack, "playback stopped at the broken frames");
        QVERIFY(near >= kFrames * 3 / 4);
        // The damage did not cut the video short, and seeking to its end after it works.
        QVERIFY(decoder.info().frameCount >= kFrames - kSlack);
        QVERIFY(test::frameNumber(decoder.frame(kFrames - 1).bgr) >= kFrames - 1 - kSlack);
    }
};

QTEST_GUILESS_MAIN(TestBrokenVideo)
#include "test_broken_video.moc"
