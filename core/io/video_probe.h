#pragma once
// What a video is, without decoding it: rate, frame count, duration and size, read by OpenCV's
// FFmpeg backend from the container (the frame decoder itself lives in core/video/).

#include "core/model/recording.h"

#include <QString>

namespace aubs {

// Throws FileError when the file is absent or OpenCV's FFmpeg backend cannot open it, or when it
// reports no frame rate or no frames.
VideoInfo probeVideo(const QString &path);

// Throws FileError when the last frame the container promises cannot be read (a file cut short
// keeps the index of the whole), naming how many frames can. Decodes a few frames (bisection).
void checkVideoComplete(const VideoInfo &info);

}  // namespace aubs
