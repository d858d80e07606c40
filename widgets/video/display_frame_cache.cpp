#include "widgets/video/display_frame_cache.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

namespace aubs {

void DisplayFrameCache::setDisplaySize(QSize size)
{
    if (size == m_size)
        return;
    m_size = size;
    m_frames.clear();
    m_undecodable.clear();
    m_bytes = 0;
}

DisplayFrameCache::Frame DisplayFrameCache::find(int index) const
{
    const auto it = m_frames.constFind(index);
    if (it == m_frames.constEnd())
        return {};
    const cv::Mat bgr = cv::imdecode(it->jpeg, cv::IMREAD_COLOR);
    if (bgr.empty())
        return {};
    return {QImage(bgr.data, bgr.cols, bgr.rows, int(bgr.step), QImage::Format_BGR888).copy(), it->index, it->timestamp};
}

DisplayFrameCache::Frame DisplayFrameCache::nearest(int index, int maxDistance) const
{
    for (int d = 0; d <= maxDistance; ++d) {
        if (m_frames.contains(index - d))
            return find(index - d);  // the earlier one first: the picture as it was just before
        if (m_frames.contains(index + d))
            return find(index + d);
    }
    return {};
}

int DisplayFrameCache::capacity() const
{
    if (m_frames.isEmpty())
        return 2;
    const qint64 mean = std::max<qint64>(1, m_bytes / m_frames.size());
    return int(std::max<qint64>(2, m_limit / mean));
}

void DisplayFrameCache::insert(const Frame &frame)
{
    const QImage bgr = frame.image.convertToFormat(QImage::Format_BGR888);
    const cv::Mat wrapped(bgr.height(), bgr.width(), CV_8UC3, const_cast<uchar *>(bgr.constBits()), size_t(bgr.bytesPerLine()));
    Stored stored;
    stored.index = frame.index;
    stored.timestamp = frame.timestamp;
    if (!cv::imencode(".jpg", wrapped, stored.jpeg, {cv::IMWRITE_JPEG_QUALITY, 92}))
        return;
    if (const auto old = m_frames.constFind(frame.index); old != m_frames.constEnd())
        m_bytes -= qint64(old->jpeg.size());
    m_bytes += qint64(stored.jpeg.size());
    m_frames.insert(frame.index, std::move(stored));
    while (m_bytes > m_limit && m_frames.size() > 1) {
        auto farthest = m_frames.begin();
        for (auto it = m_frames.begin(); it != m_frames.end(); ++it)
            if (distance(it.key()) > distance(farthest.key()))
                farthest = it;
        m_bytes -= qint64(farthest->jpeg.size());
        m_frames.erase(farthest);
    }
}

int DisplayFrameCache::nextToFill(int frameCount) const
{
    // One frame less than the budget holds, so that filling never evicts a frame of the span.
    const int span = capacity() - 1;
    const int ahead = std::max(1, span * 2 / 3), behind = span - ahead;
    const auto missing = [&](int i) { return !m_frames.contains(i) && !m_undecodable.contains(i); };
    const int last = std::min(frameCount - 1, m_cursor + ahead);
    for (int i = std::max(0, m_cursor); i <= last; ++i)
        if (missing(i))
            return i;
    // Behind the cursor, from the far end: the decoder then reads forward without seeking again.
    for (int i = std::max(0, m_cursor - behind); i < std::min(m_cursor, frameCount); ++i)
        if (missing(i))
            return i;
    return -1;
}

}  // namespace aubs
