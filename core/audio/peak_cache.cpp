#include "core/audio/peak_cache.h"

#include "core/audio/audio_decoder.h"

#include <algorithm>
#include <cmath>

namespace aubs::audio {

namespace {

qint16 quantise(float v)
{
    return qint16(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f));
}

}  // namespace

qint64 PeakCache::blockSize(int level) const
{
    qint64 size = kBaseBlock;
    for (int l = 0; l < level; ++l)
        size *= kFanout;
    return size;
}

size_t PeakCache::bytes() const
{
    size_t total = 0;
    for (const auto &l : m_levels)
        total += l.size() * sizeof(Peak);
    return total;
}

void PeakCache::appendSamples(const float *mono, qint64 count)
{
    auto &base = m_levels[0];
    qint64 i = 0;
    // Finish the block a previous call left open, one sample at a time.
    for (; i < count && m_blockFill > 0; ++i) {
        m_blockLo = std::min(m_blockLo, mono[i]);
        m_blockHi = std::max(m_blockHi, mono[i]);
        if (++m_blockFill == kBaseBlock) {
            base.push_back({quantise(m_blockLo), quantise(m_blockHi)});
            m_blockFill = 0;
        }
    }
    // Whole blocks: eight independent lanes, which the compiler turns into vector min/max.
    for (; i + kBaseBlock <= count; i += kBaseBlock) {
        float lo[8], hi[8];
        for (int l = 0; l < 8; ++l)
            lo[l] = hi[l] = mono[i + l];
        for (int k = 8; k < kBaseBlock; k += 8)
            for (int l = 0; l < 8; ++l) {
                const float v = mono[i + k + l];
                lo[l] = v < lo[l] ? v : lo[l];
                hi[l] = v > hi[l] ? v : hi[l];
            }
        float blo = lo[0], bhi = hi[0];
        for (int l = 1; l < 8; ++l) {
            blo = std::min(blo, lo[l]);
            bhi = std::max(bhi, hi[l]);
        }
        base.push_back({quantise(blo), quantise(bhi)});
    }
    // The start of the next block.
    for (; i < count; ++i) {
        m_blockLo = m_blockFill == 0 ? mono[i] : std::min(m_blockLo, mono[i]);
        m_blockHi = m_blockFill == 0 ? mono[i] : std::max(m_blockHi, mono[i]);
        ++m_blockFill;
    }
    m_samples += count;
}

// Closes the last partial block and builds the coarser levels from level 0.
void PeakCache::finish()
{
    if (m_blockFill > 0)
        m_levels[0].push_back({quantise(m_blockLo), quantise(m_blockHi)});
    m_blockFill = 0;
    while (m_levels.back().size() > 1) {
        const std::vector<Peak> &below = m_levels.back();
        std::vector<Peak> above((below.size() + kFanout - 1) / kFanout);
        for (size_t i = 0; i < above.size(); ++i) {
            const size_t from = i * kFanout;
            const size_t to = std::min(below.size(), from + kFanout);
            Peak p = below[from];
            for (size_t j = from + 1; j < to; ++j) {
                p.lo = std::min(p.lo, below[j].lo);
                p.hi = std::max(p.hi, below[j].hi);
            }
            above[i] = p;
        }
        m_levels.push_back(std::move(above));
    }
}

void PeakCache::build(AudioDecoder &decoder, const Progress &progress)
{
    *this = PeakCache();
    m_rate = decoder.sampleRate();
    m_levels.emplace_back();
    const qint64 limit = qint64(kMaxSeconds * m_rate);
    m_levels[0].reserve(size_t(std::min<double>(decoder.info().duration, kMaxSeconds) * m_rate / kBaseBlock) + 1);
    std::vector<float> block;
    std::vector<float> mono;
    for (;;) {
        block.clear();
        const qint64 n = decoder.read(block, 1 << 15);
        if (n == 0)
            break;
        mono.resize(size_t(n));
        mixToMono(block.data(), n, decoder.channels(), mono.data());
        const qint64 take = std::min(n, limit - m_samples);
        appendSamples(mono.data(), take);
        if (m_samples >= limit) {
            m_truncated = !decoder.atEnd() || take < n;
            break;
        }
        if (progress && !progress(double(m_samples) / m_rate))
            throw Cancelled{};
    }
    finish();
}

void PeakCache::build(const float *mono, qint64 count, int rate)
{
    *this = PeakCache();
    m_rate = rate;
    m_levels.emplace_back();
    m_levels[0].reserve(size_t(count / kBaseBlock + 1));
    appendSamples(mono, std::min(count, qint64(kMaxSeconds * rate)));
    m_truncated = count > m_samples;
    finish();
}

void PeakCache::envelope(double firstSample, double samplesPerColumn, int columns, float *lo, float *hi) const
{
    if (m_levels.empty() || m_samples == 0) {
        std::fill(lo, lo + columns, 1.0f);
        std::fill(hi, hi + columns, -1.0f);
        return;
    }
    // The coarsest level whose blocks are at most a quarter of a column.
    int level = 0;
    while (level + 1 < levelCount() && double(blockSize(level + 1)) * 4.0 <= samplesPerColumn)
        ++level;
    const std::vector<Peak> &peaks = m_levels[size_t(level)];
    const qint64 size = blockSize(level);
    const qint64 blocks = qint64(peaks.size());
    constexpr float scale = 1.0f / 32767.0f;
    for (int c = 0; c < columns; ++c) {
        const double from = firstSample + c * samplesPerColumn;
        const double to = from + samplesPerColumn;
        qint64 b0 = qint64(std::floor(std::max(0.0, from) / double(size)));
        qint64 b1 = qint64(std::ceil(std::min(double(m_samples), to) / double(size)));
        b1 = std::min(b1, blocks);
        if (to <= 0.0 || from >= double(m_samples) || b0 >= b1) {
            lo[c] = 1.0f;
            hi[c] = -1.0f;
            continue;
        }
        qint16 l = peaks[size_t(b0)].lo, h = peaks[size_t(b0)].hi;
        for (qint64 b = b0 + 1; b < b1; ++b) {
            l = std::min(l, peaks[size_t(b)].lo);
            h = std::max(h, peaks[size_t(b)].hi);
        }
        lo[c] = l * scale;
        hi[c] = h * scale;
    }
}

}  // namespace aubs::audio
