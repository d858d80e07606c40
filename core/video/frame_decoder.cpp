#include "core/video/frame_decoder.h"

#include "core/io/file_error.h"
#include "core/io/video_probe.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::FrameDecoder)
};

// (Opens into an out-parameter: lupdate misreads a cv::-qualified return type as a class scope.)
void openCapture(const QString &path, cv::VideoCapture *capture)
{
    capture->open(path.toStdString(), cv::CAP_FFMPEG);
    if (!capture->isOpened())
        throw FileError(path, Text::tr("cannot open the video (FFmpeg could not read this file)"));
}

}  // namespace

FrameDecoder::FrameDecoder(const QString &path, int cacheFrames)
    : m_path(path), m_info(probeVideo(path)), m_cacheSize(std::max(1, cacheFrames))
{
    openCapture(path, &m_capture);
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

DecodedFrame FrameDecoder::frame(int index)
{
    index = std::clamp(index, 0, m_info.frameCount - 1);
    for (auto it = m_cache.begin(); it != m_cache.end(); ++it) {
        if (it->index == index) {
            ++m_stats.cacheHits;
            m_cache.splice(m_cache.begin(), m_cache, it);
            return m_cache.front();
        }
    }
    DecodedFrame f = decodeTo(index);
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

DecodedFrame FrameDecoder::decodeTo(int index)
{
    // Reading forward is cheaper than seeking when the target is near: decoding from the previous
    // keyframe costs about as much as a GOP of frames anyway.
    constexpr int kForwardWindow = 48;
    const int fps = std::max(1, int(std::lround(m_info.fps)));
    // Back-offs in frames before the target; the last one restarts from the very beginning.
    const int backoffs[] = {0, fps, 4 * fps, index};
    int lastSeen = -1;
    for (size_t attempt = 0; attempt < std::size(backoffs); ++attempt) {
        const bool readOn = attempt == 0 && m_lastDecoded < index && index - m_lastDecoded <= kForwardWindow;
        if (!readOn) {
            const int start = std::max(0, index - backoffs[attempt]);
            if (start == 0) {
                m_capture.release();
                openCapture(m_path, &m_capture);  // rewinding by reopening is exact for every codec
            } else {
                m_capture.set(cv::CAP_PROP_POS_FRAMES, double(start));
            }
            ++m_stats.seeks;
            m_lastDecoded = start - 1;
        }
        DecodedFrame f;
        bool contiguous = false;  // this pass has decoded a frame before the target
        while (decodeNext(&f)) {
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
        if (contiguous && f.index < index && lastSeen >= 0) {
            // The stream ends before the declared frame count (common in AVI/WMV): trust the
            // stream, shrink the count and show its last frame.
            m_info.frameCount = lastSeen + 1;
            return lastSeen < index ? frame(lastSeen) : DecodedFrame{};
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
