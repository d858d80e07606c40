#pragma once
// The loudness frames as CSV, one row per 10 ms frame: time (seconds on the recording's clock:
// the frame's start plus the stream's offset to the video), rms_dbfs, momentary_lufs. Numbers in
// their shortest exact form ('g', 9 digits for the float columns).

#include "core/audio/speech_measures.h"

#include <QByteArray>

namespace aubs::audio {

QByteArray loudnessCsv(const LoudnessFrames &frames, double offset);

}  // namespace aubs::audio
