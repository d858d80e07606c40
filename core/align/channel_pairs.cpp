#include "core/align/channel_pairs.h"

namespace aubs::align {

double channelScale(const QString &channel)
{
    return channel.endsWith(QLatin1String("_r")) ? kAuIntensityScale : 1.0;
}

const std::vector<ChannelPair> &knownChannelPairs()
{
    static const std::vector<ChannelPair> pairs{
        {QStringLiteral("AU26_r"), QStringLiteral("jawOpen")},
        {QStringLiteral("AU45_r"), QStringLiteral("eyeBlinkLeft")},
        {QStringLiteral("AU45_r"), QStringLiteral("eyeBlinkRight")},
        {QStringLiteral("AU12_r"), QStringLiteral("mouthSmileLeft")},
        {QStringLiteral("AU12_r"), QStringLiteral("mouthSmileRight")},
        {QStringLiteral("AU25_r"), QStringLiteral("jawOpen")},
        {QStringLiteral("AU01_r"), QStringLiteral("browInnerUp")},
        {QStringLiteral("AU04_r"), QStringLiteral("browDownLeft")},
        {QStringLiteral("AU06_r"), QStringLiteral("cheekSquintLeft")},
        {QStringLiteral("AU14_r"), QStringLiteral("mouthDimpleLeft")},
    };
    return pairs;
}

}  // namespace aubs::align
