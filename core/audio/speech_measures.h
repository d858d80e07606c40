#pragma once
// Speech measures of an audio stream, as 10 ms frames on the stream's clock:
//   - RMS level of the mono mix in dBFS, 20 log10(rms) with full scale = 1.0 (sox's convention:
//     its `stats` "RMS lev dB" of the same 10 ms is the same figure); digital silence is
//     kSilenceDb rather than -inf, so the frames stay plain numbers;
//   - EBU R128 momentary loudness (LUFS, 400 ms window ending at the frame's end) over all
//     channels, by libebur128, and the stream's integrated loudness (gated) and loudness range;
//   - voice activity: intervals where the RMS level rises above an onset threshold and stays
//     above a lower release threshold (hysteresis), with short gaps bridged and short bursts
//     dropped; the thresholds adapt to each file (quiet and muffled takes too) unless given.
//
// Memory: the decoder streams, the frames are what is kept: 100 per second, 8 bytes each
// (10 hours: 29 MB).

#include "core/annotation/annotation.h"

#include <QString>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace aubs::audio {

class AudioDecoder;

constexpr double kSilenceDb = -120.0;

struct LoudnessFrames {
    double frameSeconds = 0.01;
    int sampleRate = 0;
    std::vector<float> rmsDb;          // per frame, dBFS (>= kSilenceDb)
    std::vector<float> momentaryLufs;  // per frame, LUFS; kSilenceDb where the window is silent
    double overallRmsDb = kSilenceDb;  // RMS of all samples of the mono mix, dBFS
    double peakDb = kSilenceDb;        // largest absolute sample of the mono mix, dBFS
    double integratedLufs = kSilenceDb;  // EBU R128 integrated (gated) loudness
    double loudnessRange = 0.0;        // EBU R128 LRA, LU
    qint64 samples = 0;                // sample frames measured
    int frameCount() const { return int(rmsDb.size()); }
    double frameStart(int i) const { return i * frameSeconds; }
};

// Called with the seconds measured so far; returning false cancels (measureLoudness throws
// Cancelled).
using Progress = std::function<bool(double seconds)>;
struct Cancelled {};

// Reads the decoder from its current position to the end. Throws FileError (decoding), or
// std::runtime_error when libebur128 cannot be set up for the stream.
LoudnessFrames measureLoudness(AudioDecoder &decoder, const Progress &progress = {});

struct VoiceActivityOptions {
    // Onset and release thresholds in dBFS; NaN: chosen from the file (see voiceActivity).
    double onsetDb = std::numeric_limits<double>::quiet_NaN();
    double releaseDb = std::numeric_limits<double>::quiet_NaN();
    double minSpeech = 0.10;  // seconds: shorter bursts are dropped
    double minPause = 0.20;   // seconds: shorter gaps inside speech are bridged
};

struct VoiceActivity {
    std::vector<std::pair<double, double>> intervals;  // [start, end) seconds on the stream clock
    double onsetDb = 0.0;                               // the thresholds used
    double releaseDb = 0.0;
    double speechSeconds() const;
};

// Adaptive thresholds: the onset is 20 dB above the noise floor (the 10th percentile of the
// frames) but at least 40 dB below the loud frames (the 99th percentile), and never below
// -70 dBFS; the release is 6 dB below the onset.
VoiceActivity voiceActivity(const LoudnessFrames &frames, const VoiceActivityOptions &options = {});

// The voice activity as an annotation tier "speech" (label "speech"), shifted by `offset`
// seconds onto the recording's clock (the stream's offsetToVideo), for `--include speech`.
annotation::Tier speechTier(const VoiceActivity &activity, double offset,
                            const QString &name = QStringLiteral("speech"));

// Mean RMS level (dBFS, energy mean) of the frames inside the voice activity: a recording's
// "speech loudness". kSilenceDb when there is no speech.
double meanSpeechDb(const LoudnessFrames &frames, const VoiceActivity &activity);

}  // namespace aubs::audio
