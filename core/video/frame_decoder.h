#pragma once
// Frame-accurate video decoding with OpenCV videoio (FFmpeg backend), headless.
//
// Frames are identified by their presentation timestamp, never trusted from the index alone:
// OpenCV's seek by frame index can land a few frames off with some codecs and containers (B-frames,
// AVI/WMV index quirks). So a seek goes to a point before the wanted frame and decodes forward,
// checking each decoded frame's CAP_PROP_POS_MSEC, and backs off further when it overshot.
// Reading forward from the current position (playback, small steps) never seeks.
//
// Given the keyframes (keyframe_index.h), a request is planned by what it costs: reading on from
// the current position when no keyframe lies between, else a seek that lands on the target's
// keyframe and decodes forward. The forward part can be abandoned between frames (GiveUp), so a
// caller whose user has moved on does not wait for a frame nobody wants any more.

#include "core/model/recording.h"

#include <QString>
#include <functional>
#include <list>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace aubs {

struct DecodedFrame {
    cv::Mat bgr;             // 8-bit BGR, shared (do not modify: the cache holds it too)
    int index = -1;          // frame number derived from the timestamp: round(pts * fps)
    double timestamp = 0.0;  // presentation time in seconds from the first frame
    bool isValid() const { return index >= 0 && !bgr.empty(); }
};

class FrameDecoder {
public:
    // Throws FileError naming the file when it cannot be opened or has no frames.
    explicit FrameDecoder(const QString &path, int cacheFrames = 8);

    const VideoInfo &info() const { return m_info; }

    // Asked between decoded frames while frame() works towards `target`: true makes frame() give
    // up and return an invalid frame, leaving the decoder ready for the next call.
    using GiveUp = std::function<bool(int target)>;

    // The frame shown at video time t (seconds since the first frame): the last frame whose
    // timestamp is <= t, clamped to the first and last frames.
    DecodedFrame frameAt(double seconds);
    // Frame by number (clamped to [0, frameCount - 1]).
    DecodedFrame frame(int index, const GiveUp &giveUp = {});
    int frameIndexAt(double seconds) const;

    // The keyframes' frame numbers, ascending (scanKeyframes). Without them a seek is planned
    // with fixed windows, as if every keyframe were far away.
    void setKeyframes(std::vector<int> keyframes);
    bool hasKeyframes() const { return !m_keyframes.empty(); }
    // About how many frames frame(index) would decode from where the decoder is now (0: cached).
    int framesToDecode(int index) const;
    // Whether, having decoded `target`, the decoder reaches `later` sooner by reading on than by
    // seeking: then decoding `target` first is on the way to `later`, not a detour.
    bool leadsTo(int target, int later) const;

    // Counters for benchmarks and tests.
    struct Stats {
        int cacheHits = 0;
        int seeks = 0;
        int decodedFrames = 0;
    };
    const Stats &stats() const { return m_stats; }

private:
    bool decodeNext(DecodedFrame *out);  // grab + retrieve, timestamp read back from the decoder
    DecodedFrame decodeTo(int index, const GiveUp &giveUp);
    void remember(const DecodedFrame &f);
    int keyframeAtOrBefore(int index) const;  // -1: no keyframes known
    // Frames a seek to `index` decodes, counting the ones OpenCV decodes inside the seek.
    int seekCost(int index) const;
    bool readingOnIsCheaper(int from, int to) const;  // `from`: the last frame decoded
    int seekStart(int index) const;  // the frame number to hand OpenCV's seek for `index`

    QString m_path;
    VideoInfo m_info;
    cv::VideoCapture m_capture;
    int m_lastDecoded = -1;  // index of the frame the decoder returned last (-1: before the first)
    int m_cacheSize;
    std::list<DecodedFrame> m_cache;  // most recent first
    std::vector<int> m_keyframes;
    Stats m_stats;
};

}  // namespace aubs
