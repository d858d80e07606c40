#pragma once
// Loss, repeats and reordering of one phone's stream, counted from the frame numbers of its
// packets (UDP may drop, duplicate and reorder datagrams). Memory is bounded: only the last
// kWindow frame numbers are remembered.
//
// The frame step is the smallest positive step seen (1 on a phone streaming every frame of its
// rate, 2 for 30 samples/s on a 60 fps timecode); a forward jump of n steps counts n - 1 lost
// frames, and a frame that arrives late inside the window is counted reordered and no longer
// lost. A jump back by more than kRestartSteps steps (about a minute at 60 fps: the phone
// restarted, or its timecode passed midnight) starts a new sequence and is counted as a restart.

#include <QtGlobal>
#include <array>

namespace aubs::live {

class FrameSequence {
public:
    static constexpr int kWindow = 512;
    static constexpr qint64 kRestartSteps = 4096;
    enum class Arrival { First, InOrder, Reordered, Repeat, Restart };

    Arrival add(qint32 frame);

    qint64 unique() const { return m_unique; }
    qint64 lost() const { return m_lost; }
    qint64 repeats() const { return m_repeats; }
    qint64 reordered() const { return m_reordered; }
    qint64 restarts() const { return m_restarts; }
    qint32 step() const { return m_step; }

private:
    bool seenRecently(qint32 frame) const;
    void remember(qint32 frame);

    bool m_started = false;
    qint32 m_highest = 0;
    qint32 m_step = 0;  // 0 until two frames were seen
    std::array<qint32, kWindow> m_recent{};
    int m_recentCount = 0, m_recentNext = 0;
    qint64 m_unique = 0, m_lost = 0, m_repeats = 0, m_reordered = 0, m_restarts = 0;
};

}  // namespace aubs::live
