#include "core/io/video_probe.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <cmath>
#include <opencv2/videoio.hpp>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

}  // namespace

VideoInfo probeVideo(const QString &path)
{
    if (!QFileInfo(path).isFile())
        throw FileError(path, Text::tr("cannot open: no such file"));
    // The FFmpeg backend explicitly: CAP_ANY may pick GStreamer or an image-sequence reader,
    // which count frames differently.
    cv::VideoCapture cap(QFileInfo(path).absoluteFilePath().toStdString(), cv::CAP_FFMPEG);
    if (!cap.isOpened())
        throw FileError(path, Text::tr("OpenCV's FFmpeg backend cannot open this file as a video"));
    VideoInfo info;
    info.path = path;
    info.fps = cap.get(cv::CAP_PROP_FPS);
    const double frames = cap.get(cv::CAP_PROP_FRAME_COUNT);
    info.width = int(cap.get(cv::CAP_PROP_FRAME_WIDTH));
    info.height = int(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
    if (!(info.fps > 0) || !std::isfinite(info.fps))
        throw FileError(path, Text::tr("the video reports no frame rate"));
    if (!(frames > 0))
        throw FileError(path, Text::tr("the video reports no frames"));
    info.frameCount = int(std::llround(frames));
    return info;
}

}  // namespace aubs
