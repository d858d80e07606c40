#pragma once
// Records a camera into a take: frames from cv::VideoCapture on V4L2 ("/dev/video0"), or, where
// no camera exists (this project's VMs, CI), from a video file read through the same interface
// and paced at its frame rate, as a stand-in. Each frame is stamped with hostClockNs() as it is
// grabbed (the clock of the take's blend-shape rows, host_clock.h) and written to a Motion-JPEG
// AVI, its stamp to video_frames.csv (`index,host_ns`), one line per frame written through.
//
// Like a take's CSV, both files grow while recording (the exception to atomic writes): a kill
// leaves every frame written so far (FFmpeg reads an AVI without its closing index). A device
// that stops delivering frames (unplugged, end of the stand-in file) stops this stream with a
// message, never the take.

#include <QFile>
#include <QString>
#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

namespace cv {
class VideoCapture;
class VideoWriter;
}  // namespace cv

namespace aubs::live {

class WebcamRecorder {
public:
    // source: a V4L2 device path or a video file. Opens it and the outputs in dir (video.avi,
    // video_frames.csv); throws FileError when either cannot be opened.
    WebcamRecorder(const QString &source, const QString &dir);
    ~WebcamRecorder();
    WebcamRecorder(const WebcamRecorder &) = delete;
    WebcamRecorder &operator=(const WebcamRecorder &) = delete;

    void start();
    // Stops and closes the files; the stream's message (empty when it ran until stopped).
    QString stop();

    qint64 frames() const { return m_frames.load(); }
    QString videoPath() const;
    QString timestampsPath() const;
    // Set when the device stopped on its own (read by stop() after the thread ended).
    QString message() const;

private:
    void run();

    QString m_source, m_dir;
    bool m_isFile = false;
    double m_fps = 30.0;
    std::unique_ptr<cv::VideoCapture> m_capture;
    std::unique_ptr<cv::VideoWriter> m_writer;
    QFile m_stamps;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::atomic<qint64> m_frames{0};
    mutable std::mutex m_messageMutex;
    QString m_message;
};

}  // namespace aubs::live
