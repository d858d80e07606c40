#include "core/audio/loudness_csv.h"

namespace aubs::audio {

QByteArray loudnessCsv(const LoudnessFrames &frames, double offset)
{
    QByteArray out;
    out.reserve(frames.frameCount() * 32 + 64);
    out += "time,rms_dbfs,momentary_lufs\n";
    for (int i = 0; i < frames.frameCount(); ++i) {
        out += QByteArray::number(frames.frameStart(i) + offset, 'g', 12);
        out += ',';
        out += QByteArray::number(double(frames.rmsDb[size_t(i)]), 'g', 9);
        out += ',';
        out += QByteArray::number(double(frames.momentaryLufs[size_t(i)]), 'g', 9);
        out += '\n';
    }
    return out;
}

}  // namespace aubs::audio
