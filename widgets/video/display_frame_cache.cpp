#include "widgets/video/display_frame_cache.h"

#include <algorithm>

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

const DisplayFrameCache::Frame *DisplayFrameCache::find(int index) const
{
    const auto it = m_frames.constFind(index);
    return it == m_frames.constEnd() ? nullptr : &it.value();
}

int DisplayFrameCache::capacity() const
{
    return m_frameBytes > 0 ? int(std::max<qint64>(2, m_limit / m_frameBytes)) : 2;
}

void DisplayFrameCache::insert(int index, Frame frame)
{
    const qint64 size = frame.image.sizeInBytes();
    if (const auto old = m_frames.constFind(index); old != m_frames.constEnd())
        m_bytes -= old->image.sizeInBytes();
    m_frames.insert(index, std::move(frame));
    m_bytes += size;
    m_frameBytes = size;
    while (m_bytes > m_limit && m_frames.size() > 1) {
        auto farthest = m_frames.begin();
        for (auto it = m_frames.begin(); it != m_frames.end(); ++it)
            if (distance(it.key()) > distance(farthest.key()))
                farthest = it;
        m_bytes -= farthest->image.sizeInBytes();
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
