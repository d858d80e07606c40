#include "core/video/keyframe_index.h"

#include "core/io/file_error.h"
#include "core/video/open_video.h"

#include <opencv2/videoio.hpp>

namespace aubs {

std::vector<int> scanKeyframes(const QString &path, const std::atomic<bool> *cancel)
{
    cv::VideoCapture raw;
    try {
        openVideo(path, &raw, {cv::CAP_PROP_FORMAT, -1});
    } catch (const FileError &) {
        return {};  // no index: the decoder (which reports the error) seeks without one
    }
    // A backend that ignores the raw-mode request would decode every frame here instead.
    if (raw.get(cv::CAP_PROP_FORMAT) != -1)
        return {};
    std::vector<int> keyframes;
    for (int packet = 0; raw.grab(); ++packet) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return {};
        if (raw.get(cv::CAP_PROP_LRF_HAS_KEY_FRAME) != 0)
            keyframes.push_back(packet);
    }
    return keyframes;
}

}  // namespace aubs
