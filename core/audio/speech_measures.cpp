#include "core/audio/speech_measures.h"

#include "core/audio/audio_decoder.h"

#include <algorithm>
#include <cmath>
#include <ebur128.h>
#include <memory>
#include <stdexcept>

namespace aubs::audio {

namespace {

double powerToDb(double meanSquare)
{
    return meanSquare > 0.0 ? std::max(kSilenceDb, 10.0 * std::log10(meanSquare)) : kSilenceDb;
}

struct EburCloser {
    void operator()(ebur128_state *s) const { ebur128_destroy(&s); }
};

double percentile(std::vector<float> values, double p)
{
    if (values.empty())
        return kSilenceDb;
    const size_t k = std::min(values.size() - 1, size_t(p * double(values.size() - 1) + 0.5));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
}

}  // namespace

LoudnessFrames measureLoudness(AudioDecoder &decoder, const Progress &progress)
{
    const int rate = decoder.sampleRate();
    const int channels = decoder.channels();
    std::unique_ptr<ebur128_state, EburCloser> ebur(
        ebur128_init(unsigned(channels), static_cast<unsigned long>(rate), EBUR128_MODE_M | EBUR128_MODE_I | EBUR128_MODE_LRA));
    if (!ebur)
        throw std::runtime_error("libebur128 cannot measure this stream");

    LoudnessFrames out;
    out.sampleRate = rate;
    std::vector<float> block;
    std::vector<float> mono;
    double totalSquares = 0.0;
    double peak = 0.0;
    qint64 frameIndex = 0;
    for (;;) {
        // Frame k holds samples [round(k * rate / 100), round((k + 1) * rate / 100)): exact 10 ms
        // frames at rates that 100 does not divide (22,050 Hz).
        const qint64 from = (frameIndex * rate + 50) / 100;
        const qint64 to = ((frameIndex + 1) * rate + 50) / 100;
        block.clear();
        const qint64 n = decoder.read(block, to - from);
        if (n == 0)
            break;
        mono.resize(size_t(n));
        mixToMono(block.data(), n, channels, mono.data());
        double squares = 0.0;
        for (const float x : mono) {
            squares += double(x) * x;
            peak = std::max(peak, double(std::abs(x)));
        }
        totalSquares += squares;
        out.samples += n;
        out.rmsDb.push_back(float(powerToDb(squares / double(n))));
        if (ebur128_add_frames_float(ebur.get(), block.data(), size_t(n)) != EBUR128_SUCCESS)
            throw std::runtime_error("libebur128 refused the samples");
        double momentary = -HUGE_VAL;
        ebur128_loudness_momentary(ebur.get(), &momentary);
        out.momentaryLufs.push_back(float(std::isfinite(momentary) ? std::max(momentary, kSilenceDb) : kSilenceDb));
        ++frameIndex;
        if (progress && frameIndex % 1000 == 0 && !progress(double(out.samples) / rate))
            throw Cancelled{};
        if (n < to - from)
            break;
    }
    out.overallRmsDb = out.samples ? powerToDb(totalSquares / double(out.samples)) : kSilenceDb;
    out.peakDb = peak > 0.0 ? std::max(kSilenceDb, 20.0 * std::log10(peak)) : kSilenceDb;
    double integrated = -HUGE_VAL;
    if (ebur128_loudness_global(ebur.get(), &integrated) == EBUR128_SUCCESS && std::isfinite(integrated))
        out.integratedLufs = integrated;
    double range = 0.0;
    if (ebur128_loudness_range(ebur.get(), &range) == EBUR128_SUCCESS && std::isfinite(range))
        out.loudnessRange = range;
    return out;
}

double VoiceActivity::speechSeconds() const
{
    double total = 0.0;
    for (const auto &[s, e] : intervals)
        total += e - s;
    return total;
}

VoiceActivity voiceActivity(const LoudnessFrames &frames, const VoiceActivityOptions &options)
{
    VoiceActivity result;
    const double floorDb = percentile(frames.rmsDb, 0.10);
    const double loudDb = percentile(frames.rmsDb, 0.99);
    result.onsetDb = std::isnan(options.onsetDb) ? std::max({floorDb + 20.0, loudDb - 40.0, -70.0}) : options.onsetDb;
    result.releaseDb = std::isnan(options.releaseDb) ? result.onsetDb - 6.0 : options.releaseDb;

    // Hysteresis: speech starts at a frame at or above the onset and lasts while frames stay at
    // or above the release.
    std::vector<std::pair<double, double>> raw;
    bool inSpeech = false;
    double start = 0.0;
    const double dt = frames.frameSeconds;
    const double end = double(frames.samples) / std::max(1, frames.sampleRate);
    for (int i = 0; i < frames.frameCount(); ++i) {
        const double db = frames.rmsDb[size_t(i)];
        if (!inSpeech && db >= result.onsetDb) {
            inSpeech = true;
            start = i * dt;
        } else if (inSpeech && db < result.releaseDb) {
            inSpeech = false;
            raw.emplace_back(start, i * dt);
        }
    }
    if (inSpeech)
        raw.emplace_back(start, end);
    // Bridge short pauses, then drop short bursts.
    std::vector<std::pair<double, double>> bridged;
    for (const auto &iv : raw) {
        if (!bridged.empty() && iv.first - bridged.back().second < options.minPause)
            bridged.back().second = iv.second;
        else
            bridged.push_back(iv);
    }
    for (const auto &iv : bridged)
        if (iv.second - iv.first >= options.minSpeech)
            result.intervals.push_back(iv);
    return result;
}

annotation::Tier speechTier(const VoiceActivity &activity, double offset, const QString &name)
{
    annotation::Tier tier(name);
    std::vector<annotation::Annotation> list;
    for (const auto &[s, e] : activity.intervals) {
        annotation::Annotation a;
        a.start = s + offset;
        a.end = e + offset;
        a.label = QStringLiteral("speech");
        list.push_back(a);
    }
    tier.assign(std::move(list));
    return tier;
}

double meanSpeechDb(const LoudnessFrames &frames, const VoiceActivity &activity)
{
    double power = 0.0;
    qint64 count = 0;
    for (const auto &[s, e] : activity.intervals) {
        const int from = std::max(0, int(std::floor(s / frames.frameSeconds + 1e-9)));
        const int to = std::min(frames.frameCount(), int(std::ceil(e / frames.frameSeconds - 1e-9)));
        for (int i = from; i < to; ++i) {
            power += std::pow(10.0, frames.rmsDb[size_t(i)] / 10.0);
            ++count;
        }
    }
    return count ? powerToDb(power / double(count)) : kSilenceDb;
}

}  // namespace aubs::audio
