#pragma once
// The time axis shared by the views under the video: the clock's range drawn between a left
// gutter (track or tier names) and a right margin. The timeline and the annotation tracks use the
// same one, so the two line up.

#include "widgets/session/clock.h"

#include <algorithm>

namespace aubs {

struct ClockAxis {
    static constexpr int kGutter = 210;  // names
    static constexpr int kMargin = 8;

    double start = 0.0, span = 1.0;  // seconds
    double width = 1.0;              // pixels between gutter and margin

    static ClockAxis of(const Clock &clock, int viewWidth)
    {
        return {clock.rangeStart(), std::max(1e-6, clock.rangeEnd() - clock.rangeStart()),
                double(std::max(1, viewWidth - kGutter - kMargin))};
    }
    double xOf(double seconds) const { return kGutter + (seconds - start) / span * width; }
    double timeAtX(double x) const { return start + (x - kGutter) / width * span; }
};

}  // namespace aubs
