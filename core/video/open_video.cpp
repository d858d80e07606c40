#include "core/video/open_video.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

namespace aubs {

void openVideo(const QString &path, cv::VideoCapture *capture, const std::vector<int> &params)
{
    if (!QFileInfo(path).isFile())
        throw FileError(path, QCoreApplication::translate("aubs", "cannot open: no such file"));
    capture->open(QFile::encodeName(QFileInfo(path).absoluteFilePath()).toStdString(), cv::CAP_FFMPEG, params);
    if (!capture->isOpened())
        throw FileError(path, QCoreApplication::translate("aubs", "OpenCV's FFmpeg backend cannot open this file as a video"));
}

}  // namespace aubs
