#pragma once
// A video file written all-or-nothing: frames go to a temporary file beside the target
// (core/io/atomic_write.h, AtomicOutput) with the first codec OpenCV's FFmpeg build accepts here,
// H.264 (avc1) where the encoder exists, MPEG-4 Part 2 (mp4v) otherwise, then Motion JPEG.
// cv::VideoWriter reports no write error (write() returns nothing, a full disk is silent), so
// finish() reads the finished file back and requires every frame written to be in it before
// the file replaces the target.

#include "core/io/atomic_write.h"

#include <QString>
#include <opencv2/videoio.hpp>

#include <optional>

namespace aubs {

class VideoOutput {
public:
    VideoOutput(QString path, double fps, const WriteOptions &options = {});
    // Opens the encoder on the first frame (its size is the video's). Throws FileError.
    void write(const cv::Mat &frame);
    // Closes the encoder, checks the file holds every frame, moves it into place. Throws FileError.
    void finish();
    int frames() const { return m_frames; }
    const QString &codec() const { return m_codec; }

private:
    QString m_path;
    double m_fps;
    AtomicOutput m_output;
    cv::VideoWriter m_writer;
    QString m_codec;
    int m_frames = 0;
};

}  // namespace aubs
