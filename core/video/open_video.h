#pragma once
// The one way aubs opens a video file: OpenCV's FFmpeg backend, named explicitly. CAP_ANY may
// pick GStreamer or an image-sequence reader, which count frames differently and print warnings
// of their own, so a file FFmpeg cannot read is an error, never a second try with another
// backend. The path goes in the file system's encoding (QFile::encodeName): non-ASCII names open.
// Used by video_probe, video_similarity, frame_decoder, keyframe_index and `aubs render --video`.

#include <QString>
#include <opencv2/videoio.hpp>
#include <vector>

namespace aubs {

// Opens path into *capture, with OpenCV open parameters (e.g. {cv::CAP_PROP_FORMAT, -1} for raw
// packets). Throws FileError naming the file when it is not a file or FFmpeg cannot open it.
// (An out-parameter: lupdate misreads a cv::-qualified return type as a class scope.)
void openVideo(const QString &path, cv::VideoCapture *capture, const std::vector<int> &params = {});

}  // namespace aubs
