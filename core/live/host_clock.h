#pragma once
// The one clock every live stream is stamped with on arrival (packets, webcam frames, audio
// buffers), so that a take's streams line up: the host's monotonic clock (CLOCK_MONOTONIC on
// Linux) in nanoseconds. It never jumps with the wall clock; its zero is arbitrary (boot).

#include <QtGlobal>
#include <chrono>

namespace aubs::live {

inline qint64 hostClockNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace aubs::live
