#include "core/live/webcam_recorder.h"

#include "core/io/file_error.h"
#include "core/live/host_clock.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <chrono>
#include <opencv2/videoio.hpp>

namespace aubs::live {

namespace {
// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::live)
};
}  // namespace

WebcamRecorder::WebcamRecorder(const QString &source, const QString &dir)
    : m_source(source), m_dir(dir), m_capture(std::make_unique<cv::VideoCapture>()), m_writer(std::make_unique<cv::VideoWriter>())
{
    m_isFile = QFileInfo(source).isFile();
    const bool opened = m_isFile ? m_capture->open(source.toStdString(), cv::CAP_FFMPEG)
                                 : m_capture->open(source.toStdString(), cv::CAP_V4L2);
    if (!opened)
        throw FileError(source, m_isFile ? Text::tr("cannot open the video file standing in for a camera")
                                         : Text::tr("cannot open the camera (V4L2): no such device, or it is in use"));
    const double fps = m_capture->get(cv::CAP_PROP_FPS);
    m_fps = fps > 0 && fps <= 240 ? fps : 30.0;
    const int w = int(m_capture->get(cv::CAP_PROP_FRAME_WIDTH)), h = int(m_capture->get(cv::CAP_PROP_FRAME_HEIGHT));
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192)
        throw FileError(source, Text::tr("the camera reports a frame size of %1 x %2").arg(w).arg(h));
    if (!QDir().mkpath(dir))
        throw FileError(dir, Text::tr("cannot create the folder"));
    if (!m_writer->open(videoPath().toStdString(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), m_fps, cv::Size(w, h)))
        throw FileError(videoPath(), Text::tr("cannot write a Motion-JPEG AVI here"));
    m_stamps.setFileName(timestampsPath());
    if (!m_stamps.open(QIODevice::WriteOnly | QIODevice::Unbuffered) || m_stamps.write("frame,host_ns\n") < 0)
        throw FileError(timestampsPath(), Text::tr("cannot write: %1").arg(m_stamps.errorString()));
}

WebcamRecorder::~WebcamRecorder()
{
    stop();
}

QString WebcamRecorder::videoPath() const { return QDir(m_dir).filePath(QStringLiteral("video.avi")); }
QString WebcamRecorder::timestampsPath() const { return QDir(m_dir).filePath(QStringLiteral("video_frames.csv")); }

QString WebcamRecorder::message() const
{
    std::lock_guard lock(m_messageMutex);
    return m_message;
}

void WebcamRecorder::start()
{
    if (m_thread.joinable())
        return;
    m_stop = false;
    m_thread = std::thread([this] { run(); });
}

QString WebcamRecorder::stop()
{
    m_stop = true;
    if (m_thread.joinable())
        m_thread.join();
    m_writer->release();
    m_stamps.close();
    return message();
}

void WebcamRecorder::run()
{
    const auto setMessage = [this](const QString &m) {
        std::lock_guard lock(m_messageMutex);
        m_message = m;
    };
    const qint64 start = hostClockNs();
    cv::Mat frame;
    while (!m_stop) {
        if (m_isFile) {  // a file reads as fast as it decodes: pace it like the camera it stands for
            const qint64 due = start + qint64(double(m_frames.load()) * 1e9 / m_fps);
            std::this_thread::sleep_for(std::chrono::nanoseconds(std::max<qint64>(0, due - hostClockNs())));
        }
        if (!m_capture->read(frame) || frame.empty()) {
            setMessage(m_isFile ? Text::tr("the camera stand-in %1 ended after %2 frames: video stopped, the take goes on").arg(m_source).arg(m_frames.load())
                                : Text::tr("the camera %1 stopped delivering frames after %2: video stopped, the take goes on").arg(m_source).arg(m_frames.load()));
            return;
        }
        const qint64 stamp = hostClockNs();
        m_writer->write(frame);
        const QByteArray line = QByteArray::number(m_frames.load()) + ',' + QByteArray::number(stamp) + '\n';
        if (m_stamps.write(line) != line.size()) {
            setMessage(Text::tr("%1: cannot write: %2; video stopped, the take goes on").arg(timestampsPath(), m_stamps.errorString()));
            return;
        }
        ++m_frames;
    }
}

}  // namespace aubs::live
