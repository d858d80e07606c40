#include "core/io/video_output.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFile>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::VideoOutput)
};

}  // namespace

VideoOutput::VideoOutput(QString path, double fps, const WriteOptions &options)
    : m_path(std::move(path)), m_fps(fps), m_output(m_path, options)
{
}

void VideoOutput::write(const cv::Mat &frame)
{
    if (!m_writer.isOpened()) {
        for (const char *f : {"avc1", "mp4v", "MJPG"}) {
            if (m_writer.open(QFile::encodeName(m_output.writePath()).toStdString(), cv::CAP_FFMPEG,
                              cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), m_fps, frame.size(), true)) {
                m_codec = QString::fromLatin1(f);
                break;
            }
        }
        if (!m_writer.isOpened())
            throw FileError(m_path, Text::tr("no video encoder (avc1, mp4v, MJPG) could open the file for writing"));
    }
    m_writer.write(frame);
    ++m_frames;
}

void VideoOutput::finish()
{
    m_writer.release();
    if (m_output.inPlace()) {  // a device (/dev/null): nothing to read back
        m_output.commit();
        return;
    }
    cv::VideoCapture check(QFile::encodeName(m_output.writePath()).toStdString(), cv::CAP_FFMPEG);
    int found = 0;
    if (check.isOpened()) {
        cv::Mat frame;
        while (found < m_frames && check.grab())
            ++found;
    }
    if (found < m_frames)
        throw FileError(m_path, Text::tr("cannot write: the finished video holds %1 of the %2 frames written "
                                   "(the disk may be full)").arg(found).arg(m_frames));
    m_output.commit();
}

}  // namespace aubs
