#include "core/io/video_probe.h"

#include "core/io/file_error.h"
#include "core/video/open_video.h"

#include <QCoreApplication>
#include <cmath>
#include <opencv2/videoio.hpp>

namespace aubs {

VideoInfo probeVideo(const QString &path)
{
    const auto tr = [](const char *text) { return QCoreApplication::translate("aubs", text); };
    cv::VideoCapture cap;
    openVideo(path, &cap);
    VideoInfo info;
    info.path = path;
    info.fps = cap.get(cv::CAP_PROP_FPS);
    const double frames = cap.get(cv::CAP_PROP_FRAME_COUNT);
    info.width = int(cap.get(cv::CAP_PROP_FRAME_WIDTH));
    info.height = int(cap.get(cv::CAP_PROP_FRAME_HEIGHT));
    if (!(info.fps > 0) || !std::isfinite(info.fps))
        throw FileError(path, tr("the video reports no frame rate"));
    if (!(frames > 0))
        throw FileError(path, tr("the video reports no frames"));
    info.frameCount = int(std::llround(frames));
    return info;
}

}  // namespace aubs
