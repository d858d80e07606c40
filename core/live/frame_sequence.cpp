#include "core/live/frame_sequence.h"

#include <algorithm>

namespace aubs::live {

bool FrameSequence::seenRecently(qint32 frame) const
{
    return std::find(m_recent.begin(), m_recent.begin() + m_recentCount, frame) != m_recent.begin() + m_recentCount;
}

void FrameSequence::remember(qint32 frame)
{
    m_recent[size_t(m_recentNext)] = frame;
    m_recentNext = (m_recentNext + 1) % kWindow;
    m_recentCount = std::min(m_recentCount + 1, kWindow);
}

FrameSequence::Arrival FrameSequence::add(qint32 frame)
{
    if (!m_started) {
        m_started = true;
        m_highest = frame;
        remember(frame);
        ++m_unique;
        return Arrival::First;
    }
    const qint64 ahead = qint64(frame) - m_highest;
    if (ahead > 0) {
        // A step smaller than the one assumed means the earlier gaps were not all losses; the
        // losses counted so far stay (at most the first gap's worth), the step is corrected.
        if (m_step == 0 || ahead < m_step)
            m_step = qint32(std::min<qint64>(ahead, kWindow));
        m_lost += std::max<qint64>(0, ahead / m_step - 1);
        m_highest = frame;
        remember(frame);
        ++m_unique;
        return Arrival::InOrder;
    }
    if (seenRecently(frame)) {
        ++m_repeats;
        return Arrival::Repeat;
    }
    const qint64 behind = -ahead;
    if (behind > kRestartSteps * std::max<qint32>(1, m_step)) {
        ++m_restarts;
        m_highest = frame;
        m_recentCount = m_recentNext = 0;
        remember(frame);
        ++m_unique;
        return Arrival::Restart;
    }
    ++m_reordered;
    if (m_lost > 0)
        --m_lost;  // counted lost when the frames after it arrived
    remember(frame);
    ++m_unique;
    return Arrival::Reordered;
}

}  // namespace aubs::live
