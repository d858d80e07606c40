#pragma once
// The domain facts lag estimation rests on, in one place for the lag estimator, the paper's
// training-pair correction and the studio's lag panel: which AU goes with which blend shape, and
// the scale that puts OpenFace's AU intensities (0-5) on the blend shapes' 0-1 axis.

#include "core/align/lag_estimator.h"

#include <vector>

namespace aubs::align {

// AU intensities are divided by 5, as the paper does.
inline constexpr double kAuIntensityScale = 1.0 / 5.0;

// The scale a channel is compared and drawn at: kAuIntensityScale for an AU intensity ("AU26_r"),
// 1 for anything else (blend shapes, AU presence "_c").
double channelScale(const QString &channel);

// The pairs offered for lag estimation: one AU and the blend shape that mostly shows it, the
// paper's AU26_r-jawOpen first.
const std::vector<ChannelPair> &knownChannelPairs();

}  // namespace aubs::align
