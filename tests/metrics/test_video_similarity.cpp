// SSIM, PSNR and the difference boxes against tools/metrics/reference_ssim.py, and the whole
// video comparison on videos written with OpenCV (FFmpeg) here.

#include "core/io/file_error.h"
#include "core/metrics/video_similarity.h"
#include "test_support.h"

#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

using namespace aubs::metrics;

namespace {

// The images reference_ssim.py defines.
std::pair<cv::Mat, cv::Mat> referenceImages()
{
    cv::Mat a(24, 32, CV_8UC1);
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 32; ++x)
            a.at<uchar>(y, x) = uchar((7 * x + 13 * y + (x * y) % 11) % 256);
    cv::Mat b = a.clone();
    for (int y = 8; y < 13; ++y)
        for (int x = 10; x < 16; ++x)
            b.at<uchar>(y, x) = uchar(255 - b.at<uchar>(y, x));
    return {a, b};
}

// A frame with a soft gradient background and a face-sized bright disc; shifted discs make the
// "prediction" differ.
cv::Mat frame(int i, int dx)
{
    cv::Mat f(120, 160, CV_8UC3);
    for (int y = 0; y < f.rows; ++y)
        for (int x = 0; x < f.cols; ++x)
            f.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x), uchar(y * 2), uchar(100));
    cv::circle(f, {60 + dx + i % 5, 60}, 20, cv::Scalar(250, 250, 250), cv::FILLED);
    return f;
}

QString writeVideo(const QString &path, int frames, int diffFrom)
{
    cv::VideoWriter w(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {160, 120});
    if (!w.isOpened())
        return {};
    for (int i = 0; i < frames; ++i)
        w.write(frame(i, i >= diffFrom ? 25 : 0));
    return path;
}

}  // namespace

class TestVideoSimilarity : public QObject {
    Q_OBJECT
private slots:
    void ssimMatchesTheScipyReference()
    {
        const auto [a, b] = referenceImages();
        QVERIFY(std::abs(ssim(a, b, SsimWindow::PaperUniform7) - 0.80193048787098353) < 1e-12);
        QVERIFY(std::abs(ssim(a, b, SsimWindow::Gaussian11) - 0.71561879326388833) < 1e-9);
        QVERIFY(std::abs(ssim(a, a) - 1.0) < 1e-12);
    }

    void psnrWithoutAndWithTheNotebooksWrapAround()
    {
        const auto [a, b] = referenceImages();
        QVERIFY(std::abs(psnr(a, b) - 16.622256212136072) < 1e-12);
        QVERIFY(std::abs(psnrPaperUint8(a, b) - 41.152428069308002) < 1e-12);
        // Uniform 100 vs 110: MSE 100, PSNR 20 log10(25.5); the wrap-around agrees here (10^2 < 256).
        const cv::Mat x(8, 8, CV_8UC3, cv::Scalar::all(100)), y(8, 8, CV_8UC3, cv::Scalar::all(110));
        QVERIFY(std::abs(psnr(x, y) - 20 * std::log10(25.5)) < 1e-12);
        QVERIFY(std::isinf(psnr(x, x)));
    }

    void differenceBoxesCoverTheChangedBlock()
    {
        cv::Mat a(100, 100, CV_8UC1, cv::Scalar(120)), b = a.clone();
        cv::randu(a, 60, 200);
        a.copyTo(b);
        cv::rectangle(b, {40, 30, 20, 15}, cv::Scalar(255), cv::FILLED);
        cv::Mat map;
        ssim(a, b, SsimWindow::PaperUniform7, &map);
        const DifferenceRegions r = differenceRegions(map);
        QVERIFY(!r.boxes.empty());
        const cv::Rect changed(40, 30, 20, 15);
        bool covered = false;
        for (const cv::Rect &box : r.boxes)
            covered = covered || (box & changed).area() > changed.area() / 2;
        QVERIFY(covered);
    }

    void comparesRealVideoFiles()
    {
        QTemporaryDir dir;
        const QString a = writeVideo(dir.filePath("gt.avi"), 20, 1000), b = writeVideo(dir.filePath("pred.avi"), 24, 10);
        if (a.isEmpty() || b.isEmpty())
            AUBS_SKIP_UNLESS_CI("this OpenCV build cannot write MJPG AVI");
        VideoComparisonOptions o;
        o.differenceVideoPath = dir.filePath("diff.mp4");
        int calls = 0;
        o.progress = [&](int, int) { ++calls; };
        const VideoComparison c = compareVideos(a, b, o);
        QCOMPARE(int(c.frames.size()), 20);  // the shorter video
        QCOMPARE(calls, 20);
        QCOMPARE(c.width, 160);
        QCOMPARE(c.fps, 30.0);
        // Identical content encodes identically: the first 10 frames match exactly.
        for (int i = 0; i < 10; ++i) {
            QVERIFY(c.frames[size_t(i)].ssim > 0.9999);
            QVERIFY(std::isinf(c.frames[size_t(i)].psnr));
            QCOMPARE(c.frames[size_t(i)].regions, 0);
        }
        QCOMPARE(c.identicalFrames, 10);
        for (int i = 10; i < 20; ++i) {
            QVERIFY(c.frames[size_t(i)].ssim < 0.95);
            QVERIFY(c.frames[size_t(i)].psnr < 30);
            QVERIFY(c.frames[size_t(i)].regions >= 1);
        }
        cv::VideoCapture diff(o.differenceVideoPath.toStdString());
        QVERIFY(diff.isOpened());
        QCOMPARE(int(diff.get(cv::CAP_PROP_FRAME_COUNT)), 20);
    }

    void realFaceVideoAgainstItself()
    {
        AUBS_REQUIRE_SHARED(video, "data/real/video/single_face.mp4");
        const VideoComparison c = compareVideos(video, video);
        QCOMPARE(int(c.frames.size()), 72);
        QCOMPARE(c.identicalFrames, 72);
        QCOMPARE(c.width, 640);
        QVERIFY(std::abs(c.meanSsim - 1.0) < 1e-12);
    }

    void unreadableVideoIsAFileError()
    {
        QVERIFY_THROWS_EXCEPTION(aubs::FileError, compareVideos("/nonexistent.mp4", "/nonexistent2.mp4"));
    }
};

QTEST_GUILESS_MAIN(TestVideoSimilarity)
#include "test_video_similarity.moc"
