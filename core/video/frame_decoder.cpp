#include "core/video/frame_decoder.h"

#include "core/io/video_probe.h"
#include "core/video/open_video.h"

#include <algorithm>
#include <cmath>

namespace aubs {

namespace {

// OpenCV's FFmpeg seek to frame n (cap_ffmpeg_impl.hpp, seek()) goes to the keyframe at or before
// frame n - 16, then decodes forward to frame n - 1 inside the call. So a seek to a keyframe's
// number + 16 lands on that keyframe and decodes 16 frames; a seek to a target less than 16 frames
// after a keyframe decodes the whole GOP before it as well.
constexpr int kOpenCvSeekLead = 16;
// Without a keyframe index: read on up to this many frames rather than seek (decoding from the
// previous keyframe costs about as much as a GOP of frames anyway).
constexpr int kForwardWindow = 48;

}  // namespace

FrameDecoder::FrameDecoder(const QString &path, int cacheFrames)
    : m_path(path), m_info(probeVideo(path)), m_cacheSize(std::max(1, cacheFrames))
{
    openVideo(path, &m_capture);
}

int FrameDecoder::frameIndexAt(double seconds) const
{
    // A small epsilon so that t = i / fps (computed elsewhere) selects frame i, not i - 1.
    const int i = int(std::floor(seconds * m_info.fps + 1e-6));
    return std::clamp(i, 0, m_info.frameCount - 1);
}

DecodedFrame FrameDecoder::frameAt(double seconds)
{
    return frame(frameIndexAt(seconds));
}

void FrameDecoder::setKeyframes(std::vector<int> keyframes)
{
    m_keyframes = std::move(keyframes);
}

int FrameDecoder::keyframeAtOrBefore(int index) const
{
    const auto after = std::upper_bound(m_keyframes.begin(), m_keyframes.end(), index);
    return after == m_keyframes.begin() ? (m_keyframes.empty() ? -1 : 0) : *(after - 1);
}

int FrameDecoder::seekCost(int index) const
{
    if (m_keyframes.empty())
        return kForwardWindow;
    const int lead = index - keyframeAtOrBefore(index) >= kOpenCvSeekLead ? index : index - kOpenCvSeekLead;
    return index - keyframeAtOrBefore(std::max(0, lead)) + 1;
}

bool FrameDecoder::readingOnIsCheaper(int from, int to) const
{
    return from < to && to - from <= seekCost(to);
}

int FrameDecoder::seekStart(int index) const
{
    // Landing on the target's own keyframe leaves the decoding after it to decodeTo, frame by
    // frame, where it can be given up; handing OpenCV the target would decode all of it inside the
    // seek call.
    const int key = keyframeAtOrBefore(index);
    return key >= 0 && index - key >= kOpenCvSeekLead ? key + kOpenCvSeekLead : index;
}

int FrameDecoder::framesToDecode(int index) const
{
    index = std::clamp(index, 0, m_info.frameCount - 1);
    if (std::any_of(m_cache.begin(), m_cache.end(), [&](const DecodedFrame &f) { return f.index == index; }))
        return 0;
    return readingOnIsCheaper(m_lastDecoded, index) ? index - m_lastDecoded : seekCost(index);
}

bool FrameDecoder::leadsTo(int target, int later) const
{
    return later == target || readingOnIsCheaper(target, later);
}

DecodedFrame FrameDecoder::frame(int index, const GiveUp &giveUp)
{
    index = std::clamp(index, 0, m_info.frameCount - 1);
    for (auto it = m_cache.begin(); it != m_cache.end(); ++it) {
        if (it->index == index) {
            ++m_stats.cacheHits;
            m_cache.splice(m_cache.begin(), m_cache, it);
            return m_cache.front();
        }
    }
    DecodedFrame f = decodeTo(index, giveUp);
    if (f.isValid())
        remember(f);
    return f;
}

bool FrameDecoder::decodeNext(DecodedFrame *out)
{
    // A damaged packet (a broken frame in the middle of the file) makes one grab() fail, and the
    // packets after it decode again: OpenCV gives up on the packet, not on the stream. So only a
    // run of failures ends the stream; a shorter one skips the broken frames and plays on. At the
    // real end every grab fails at once, so the run costs little.
    constexpr int kMaxBrokenPackets = 64;
    for (int failures = 0; !m_capture.grab();)
        if (++failures >= kMaxBrokenPackets)
            return false;
    ++m_stats.decodedFrames;
    // POS_MSEC after grab() is the presentation time of the frame just grabbed, except for the
    // frames FFmpeg flushes out of the decoder at the end of a stream with B-frames: those come
    // without a timestamp and OpenCV reports 0. Only the first frame is at 0, so a 0 after any
    // other frame is the next one in decoding order.
    const double ms = m_capture.get(cv::CAP_PROP_POS_MSEC);
    if (ms <= 0.0 && m_lastDecoded >= 0) {
        out->index = m_lastDecoded + 1;
        out->timestamp = out->index / m_info.fps;
    } else {
        out->timestamp = ms / 1000.0;
        out->index = int(std::lround(out->timestamp * m_info.fps));
    }
    m_lastDecoded = out->index;
    out->bgr.release();
    return true;
}

DecodedFrame FrameDecoder::decodeTo(int index, const GiveUp &giveUp)
{
    const int fps = std::max(1, int(std::lround(m_info.fps)));
    // Back-offs in frames before the target; the last one restarts from the very beginning.
    const int backoffs[] = {0, fps, 4 * fps, index};
    int lastSeen = -1;
    for (size_t attempt = 0; attempt < std::size(backoffs); ++attempt) {
        const bool readOn = attempt == 0 && readingOnIsCheaper(m_lastDecoded, index);
        if (!readOn) {
            const int start = attempt == 0 ? seekStart(index) : std::max(0, index - backoffs[attempt]);
            if (start == 0) {
                m_capture.release();
                openVideo(m_path, &m_capture);  // rewinding by reopening is exact for every codec
            } else {
                m_capture.set(cv::CAP_PROP_POS_FRAMES, double(start));
            }
            ++m_stats.seeks;
            m_lastDecoded = start - 1;
        }
        DecodedFrame f;
        bool contiguous = false;  // this pass has decoded a frame before the target
        while (!(giveUp && giveUp(index)) && decodeNext(&f)) {
            lastSeen = std::max(lastSeen, f.index);
            // The frame itself, or the first one after a gap in the numbering (variable frame rate).
            if (f.index == index || (f.index > index && contiguous)) {
                m_capture.retrieve(f.bgr);
                return f;
            }
            if (f.index > index)
                break;  // the seek landed after the target: back off further
            contiguous = true;
        }
        if (giveUp && giveUp(index))
            return {};
        if (contiguous && f.index < index && lastSeen >= 0) {
            // The stream ends before the declared frame count (common in AVI/WMV): trust the
            // stream, shrink the count and show its last frame.
            m_info.frameCount = lastSeen + 1;
            return lastSeen < index ? frame(lastSeen, giveUp) : DecodedFrame{};
        }
    }
    return {};
}

void FrameDecoder::remember(const DecodedFrame &f)
{
    m_cache.push_front(f);
    while (int(m_cache.size()) > m_cacheSize)
        m_cache.pop_back();
}

}  // namespace aubs
