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
bool canReadFrame(cv::VideoCapture &cap, int frame)
{
    return cap.set(cv::CAP_PROP_POS_FRAMES, frame) && cap.grab();
}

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

void checkVideoComplete(const VideoInfo &info)
{
    const QString &path = info.path;
    cv::VideoCapture cap(QFileInfo(path).absoluteFilePath().toStdString(), cv::CAP_FFMPEG);
    if (!cap.isOpened())
        throw FileError(path, Text::tr("OpenCV's FFmpeg backend cannot open this file as a video"));
    // The count is what the container's index promises; a file cut short (a copy stopped half
    // way, a full disk) keeps the index of the whole. The last frame tells: when it cannot be
    // read, the last one that can is found by bisection (seeks, each decoding one frame).
    if (!canReadFrame(cap, info.frameCount - 1)) {
        int readable = 0, unreadable = info.frameCount - 1;  // frame 0 was opened, so assume it reads
        if (!canReadFrame(cap, 0))
            throw FileError(path, Text::tr("the container promises %1 frames but none can be read: the file is damaged or "
                                     "truncated").arg(info.frameCount));
        while (unreadable - readable > 1) {
            const int mid = readable + (unreadable - readable) / 2;
            (canReadFrame(cap, mid) ? readable : unreadable) = mid;
        }
        throw FileError(path, Text::tr("the container promises %1 frames but only the first %2 can be read: the file is "
                                 "truncated").arg(info.frameCount).arg(readable + 1));
    }
}

}  // namespace aubs
