#include "core/train/schedule.h"

#include <algorithm>
#include <cmath>

namespace aubs::train {

double Schedule::rateAt(int epoch, double base) const
{
    switch (kind) {
    case None:
        return base;
    case Step:
        return base * std::pow(gamma, double(epoch / std::max(stepSize, 1)));
    case MultiStep:
        return base * std::pow(gamma, double(std::count_if(milestones.begin(), milestones.end(),
                                                           [epoch](int m) { return m <= epoch; })));
    case Cosine:
        return etaMin + (base - etaMin) * (1.0 + std::cos(M_PI * double(epoch) / double(std::max(tMax, 1)))) / 2.0;
    }
    return base;
}

}  // namespace aubs::train
