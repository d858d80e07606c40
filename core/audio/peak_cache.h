#pragma once
// The waveform's multi-resolution min/max peak cache, built once from the mono mix.
//
// Level 0 holds the minimum and maximum of each block of kBaseBlock samples; each level above
// holds those of kFanout blocks of the level below (64, 256, 1,024 ... samples). A view asks for
// the envelope of pixel columns and gets each column's min/max from the coarsest level whose
// blocks are at most a quarter of a column wide, so a redraw reads at most about eight blocks
// per column, whatever the zoom: constant work per pixel, not per sample.
//
// Values are stored as 16-bit integers (full scale = 32767): an hour of 48 kHz audio takes
// 2.7 million pairs at level 0, 10.8 MB, and 14.4 MB with all levels; 10 hours 144 MB. A file
// longer than kMaxSeconds is cached up to there and says so (truncated()). The finest detail is
// the base block (1.3 ms at 48 kHz), enough for a waveform lane; samples themselves come from the
// decoder.
//
// Building appends blocks as the decoder delivers them; a reader on another thread may use the
// cache only after build() returns (the widget builds it in the background and swaps it in).

#include "core/audio/speech_measures.h"

#include <QtGlobal>
#include <vector>

namespace aubs::audio {

class AudioDecoder;

class PeakCache {
public:
    static constexpr int kBaseBlock = 64;
    static constexpr int kFanout = 4;
    static constexpr double kMaxSeconds = 24.0 * 3600.0;

    struct Peak {
        qint16 lo = 0;
        qint16 hi = 0;
    };

    // Decodes from the decoder's position to the end (mono mix). Throws FileError, Cancelled.
    void build(AudioDecoder &decoder, const Progress &progress = {});
    // For callers that have the samples already (benchmarks, tests): mono samples at `rate`.
    void build(const float *mono, qint64 count, int rate);

    int sampleRate() const { return m_rate; }
    qint64 sampleCount() const { return m_samples; }
    bool truncated() const { return m_truncated; }
    int levelCount() const { return int(m_levels.size()); }
    qint64 blockSize(int level) const;
    const std::vector<Peak> &level(int l) const { return m_levels[size_t(l)]; }
    size_t bytes() const;

    // Min and max (in [-1, 1]) of each of `columns` pixel columns, column i covering samples
    // [firstSample + i * samplesPerColumn, firstSample + (i + 1) * samplesPerColumn). Columns
    // outside the audio get lo > hi (nothing to draw).
    void envelope(double firstSample, double samplesPerColumn, int columns, float *lo, float *hi) const;

private:
    void appendSamples(const float *mono, qint64 count);
    void finish();

    int m_rate = 0;
    qint64 m_samples = 0;
    bool m_truncated = false;
    std::vector<std::vector<Peak>> m_levels;
    // The base block being filled.
    float m_blockLo = 0.0f;
    float m_blockHi = 0.0f;
    int m_blockFill = 0;
};

}  // namespace aubs::audio
