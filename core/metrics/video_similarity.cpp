#include "core/metrics/video_similarity.h"

#include "core/io/file_error.h"
#include "core/io/video_output.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <cmath>
#include <limits>
#include <optional>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace aubs::metrics {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::metrics)
};

// skimage filters with scipy.ndimage's "reflect" mode, which is OpenCV's BORDER_REFLECT.
cv::Mat windowMean(const cv::Mat &m, SsimWindow w)
{
    cv::Mat out;
    if (w == SsimWindow::PaperUniform7)
        cv::blur(m, out, cv::Size(7, 7), cv::Point(-1, -1), cv::BORDER_REFLECT);
    else
        cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5, 1.5, cv::BORDER_REFLECT);
    return out;
}

}  // namespace

QString ssimWindowName(SsimWindow w)
{
    return w == SsimWindow::PaperUniform7 ? QStringLiteral("uniform7") : QStringLiteral("gaussian11");
}

double ssim(const cv::Mat &a8, const cv::Mat &b8, SsimWindow window, cv::Mat *mapOut)
{
    CV_Assert(a8.type() == CV_8UC1 && b8.type() == CV_8UC1 && a8.size() == b8.size());
    cv::Mat a, b;
    a8.convertTo(a, CV_64F);
    b8.convertTo(b, CV_64F);
    const cv::Mat ux = windowMean(a, window), uy = windowMean(b, window);
    const cv::Mat uxx = windowMean(a.mul(a), window), uyy = windowMean(b.mul(b), window), uxy = windowMean(a.mul(b), window);
    // Sample covariance over the 49 window pixels for the paper's window (skimage's default).
    const double covNorm = window == SsimWindow::PaperUniform7 ? 49.0 / 48.0 : 1.0;
    const cv::Mat vx = covNorm * (uxx - ux.mul(ux)), vy = covNorm * (uyy - uy.mul(uy)), vxy = covNorm * (uxy - ux.mul(uy));
    const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
    cv::Mat s;
    cv::divide((2 * ux.mul(uy) + c1).mul(2 * vxy + c2), (ux.mul(ux) + uy.mul(uy) + c1).mul(vx + vy + c2), s);
    const int pad = window == SsimWindow::PaperUniform7 ? 3 : 5;
    const cv::Rect inner(pad, pad, std::max(0, s.cols - 2 * pad), std::max(0, s.rows - 2 * pad));
    const double mean = inner.area() > 0 ? cv::mean(s(inner))[0] : std::numeric_limits<double>::quiet_NaN();
    if (mapOut)
        *mapOut = s;
    return mean;
}

double psnr(const cv::Mat &a, const cv::Mat &b)
{
    CV_Assert(a.type() == b.type() && a.size() == b.size());
    cv::Mat d;
    cv::absdiff(a, b, d);  // exact on uint8; squared below in double
    d.convertTo(d, CV_64F);
    const cv::Scalar sq = cv::sum(d.mul(d));
    const double mse = sq[0] + sq[1] + sq[2] + sq[3];
    const double n = double(a.total()) * a.channels();
    return mse == 0 ? std::numeric_limits<double>::infinity() : 20.0 * std::log10(255.0 / std::sqrt(mse / n));
}

double psnrPaperUint8(const cv::Mat &a, const cv::Mat &b)
{
    CV_Assert(a.type() == b.type() && a.size() == b.size() && a.depth() == CV_8U);
    // numpy: (original - prediction) ** 2 on uint8 wraps each step modulo 256; (d mod 256)^2 mod 256
    // equals d^2 mod 256, so the absolute difference serves.
    cv::Mat d;
    cv::absdiff(a, b, d);
    double sum = 0;
    const cv::Mat flat = d.reshape(1, 1);
    for (int i = 0; i < flat.cols; ++i) {
        const int v = flat.at<uchar>(0, i);
        sum += (v * v) & 0xff;
    }
    const double mse = sum / double(flat.cols);
    return mse == 0 ? std::numeric_limits<double>::infinity() : 20.0 * std::log10(255.0 / std::sqrt(mse));
}

DifferenceRegions differenceRegions(const cv::Mat &ssimMap, double minArea)
{
    DifferenceRegions r;
    cv::Mat scaled = ssimMap * 255.0;
    scaled.convertTo(r.differenceImage, CV_8U);  // saturating: negative SSIM becomes 0, not a wrapped value
    cv::threshold(r.differenceImage, r.mask, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(r.mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    for (const auto &c : contours) {
        const double area = cv::contourArea(c);
        if (area > minArea) {
            r.boxes.push_back(cv::boundingRect(c));
            r.differingArea += area;
        }
    }
    return r;
}

namespace {

// FFmpeg first: it reads every container the studio meets, and other backends (GStreamer) print
// warnings of their own for files they cannot parse.
// The context is spelled out: lupdate does not look up Text from a second anonymous namespace.
cv::VideoCapture openVideo(const QString &path)
{
    if (!QFileInfo(path).isFile())
        throw FileError(path, QCoreApplication::translate("aubs::metrics", "no such file"));
    cv::VideoCapture v(path.toStdString(), cv::CAP_FFMPEG);
    if (!v.isOpened())
        v.open(path.toStdString(), cv::CAP_ANY);
    if (!v.isOpened())
        throw FileError(path, QCoreApplication::translate("aubs::metrics", "cannot be opened as a video"));
    return v;
}

}  // namespace

VideoComparison compareVideos(const QString &pathA, const QString &pathB, const VideoComparisonOptions &o)
{
    cv::VideoCapture a = openVideo(pathA), b = openVideo(pathB);
    VideoComparison out;
    out.pathA = pathA;
    out.pathB = pathB;
    out.window = o.window;
    out.framesA = int(a.get(cv::CAP_PROP_FRAME_COUNT));
    out.framesB = int(b.get(cv::CAP_PROP_FRAME_COUNT));
    out.fps = a.get(cv::CAP_PROP_FPS);
    const int total = std::min(out.framesA, out.framesB);
    std::optional<VideoOutput> differenceVideo;
    if (!o.differenceVideoPath.isEmpty())
        differenceVideo.emplace(o.differenceVideoPath, a.get(cv::CAP_PROP_FPS) > 0 ? a.get(cv::CAP_PROP_FPS) : 30.0);
    cv::Mat fa, fb, ga, gb, map;
    double ssimSum = 0, psnrSum = 0;
    int psnrCount = 0;
    for (int i = 0; o.maxFrames <= 0 || i < o.maxFrames; ++i) {
        if (o.cancel && o.cancel->load()) {
            out.cancelled = true;
            break;
        }
        if (!a.read(fa) || !b.read(fb))
            break;  // the shorter video ends the comparison, as in the notebook
        if (fa.size() != fb.size())
            throw FileError(pathB, Text::tr("frame %1 is %2x%3 but %4's is %5x%6; render both at one size")
                                       .arg(i).arg(fb.cols).arg(fb.rows).arg(pathA).arg(fa.cols).arg(fa.rows));
        out.width = fa.cols;
        out.height = fa.rows;
        cv::cvtColor(fa, ga, cv::COLOR_BGR2GRAY);
        cv::cvtColor(fb, gb, cv::COLOR_BGR2GRAY);
        FrameComparison f;
        f.frame = i;
        f.ssim = ssim(ga, gb, o.window, &map);
        f.psnr = psnr(fa, fb);
        f.psnrPaperUint8 = psnrPaperUint8(fa, fb);
        const DifferenceRegions regions = differenceRegions(map, o.minContourArea);
        f.regions = int(regions.boxes.size());
        f.differingArea = regions.differingArea;
        const bool worst = out.worstFrame < 0 || f.ssim < out.frames[size_t(out.worstFrame)].ssim;
        cv::Mat boxed;
        if (worst || !o.differenceVideoPath.isEmpty()) {
            cv::cvtColor(regions.differenceImage, boxed, cv::COLOR_GRAY2BGR);
            for (const cv::Rect &r : regions.boxes)
                cv::rectangle(boxed, r, cv::Scalar(36, 255, 12), 2);  // the notebook's green
        }
        if (worst) {
            out.worstFrame = i;
            cv::Mat ba = fa.clone(), bb = fb.clone();
            for (const cv::Rect &r : regions.boxes) {
                cv::rectangle(ba, r, cv::Scalar(36, 255, 12), 2);
                cv::rectangle(bb, r, cv::Scalar(36, 255, 12), 2);
            }
            cv::hconcat(std::vector<cv::Mat>{ba, bb, boxed}, out.worstFramePanel);
            if (out.worstFramePanel.cols > 1440)
                cv::resize(out.worstFramePanel, out.worstFramePanel, {}, 1440.0 / out.worstFramePanel.cols,
                           1440.0 / out.worstFramePanel.cols, cv::INTER_AREA);
        }
        if (differenceVideo)
            differenceVideo->write(boxed);
        ssimSum += f.ssim;
        if (std::isfinite(f.psnr)) {
            psnrSum += f.psnr;
            ++psnrCount;
        } else {
            ++out.identicalFrames;
        }
        out.frames.push_back(f);
        if (o.progress)
            o.progress(i + 1, total);
    }
    if (differenceVideo && differenceVideo->frames() > 0)
        differenceVideo->finish();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.meanSsim = out.frames.empty() ? nan : ssimSum / double(out.frames.size());
    out.meanPsnr = psnrCount > 0 ? psnrSum / psnrCount : (out.frames.empty() ? nan : std::numeric_limits<double>::infinity());
    return out;
}

}  // namespace aubs::metrics
