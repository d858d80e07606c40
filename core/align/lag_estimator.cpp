#include "core/align/lag_estimator.h"

#include "core/align/cross_correlation.h"
#include "core/align/smoothing.h"
#include "core/io/file_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aubs::align {

LagOptions paperPreset()
{
    LagOptions o;
    o.method = QStringLiteral("paper");
    return o;
}

LagOptions nccPreset()
{
    LagOptions o;
    o.method = QStringLiteral("ncc");
    o.score = Score::Normalised;
    o.bridgeInvalid = true;
    o.minOverlap = 0.5;  // a coefficient over a few samples at the extreme lags is noise
    o.subSample = true;
    return o;
}

LagOptions nccTimePreset()
{
    LagOptions o = nccPreset();
    o.method = QStringLiteral("ncc-time");
    o.timeBase = TimeBase::Timestamps;
    return o;
}

QStringList presetNames()
{
    return {QStringLiteral("paper"), QStringLiteral("ncc"), QStringLiteral("ncc-time")};
}

std::optional<LagOptions> presetByName(const QString &name)
{
    if (name == QLatin1String("paper"))
        return paperPreset();
    if (name == QLatin1String("ncc"))
        return nccPreset();
    if (name == QLatin1String("ncc-time"))
        return nccTimePreset();
    return std::nullopt;
}

std::vector<double> paperSmoothing(std::span<const double> x, const LagOptions &options)
{
    const std::vector<double> averaged = trailingMovingAverageMeanFill(x, options.movingAverageWindow);
    return savitzkyGolay(averaged, options.savgolWindow, options.savgolOrder);
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void removeMean(std::vector<double> &x)
{
    double s = 0.0;
    for (double v : x)
        s += v;
    const double mean = s / double(x.size());
    for (double &v : x)
        v -= mean;
}

// Pearson coefficient per lag over the overlap, from the raw correlation of the same signals
// and prefix sums (O(n) instead of one pass per lag). NaN where either overlap is constant.
std::vector<double> normalisedCurve(std::span<const double> a, std::span<const double> b,
                                    const std::vector<double> &raw)
{
    const int n = int(a.size()), m = int(b.size());
    std::vector<double> pa(size_t(n) + 1, 0.0), paa(size_t(n) + 1, 0.0);
    std::vector<double> pb(size_t(m) + 1, 0.0), pbb(size_t(m) + 1, 0.0);
    for (int i = 0; i < n; ++i) {
        pa[size_t(i) + 1] = pa[size_t(i)] + a[size_t(i)];
        paa[size_t(i) + 1] = paa[size_t(i)] + a[size_t(i)] * a[size_t(i)];
    }
    for (int i = 0; i < m; ++i) {
        pb[size_t(i) + 1] = pb[size_t(i)] + b[size_t(i)];
        pbb[size_t(i) + 1] = pbb[size_t(i)] + b[size_t(i)] * b[size_t(i)];
    }
    // Variances below this share of the total energy are rounding noise: a flat overlap.
    const double floorA = 1e-12 * paa[size_t(n)], floorB = 1e-12 * pbb[size_t(m)];
    std::vector<double> r(raw.size(), kNaN);
    for (size_t i = 0; i < raw.size(); ++i) {
        const int k = fullCorrelationLag(int(i), m);
        const int a0 = std::max(0, k), a1 = std::min(n, m + k);
        const int b0 = std::max(0, -k), b1 = b0 + (a1 - a0);
        const double len = double(a1 - a0);
        if (len < 2)
            continue;
        const double sa = pa[size_t(a1)] - pa[size_t(a0)], sb = pb[size_t(b1)] - pb[size_t(b0)];
        const double va = paa[size_t(a1)] - paa[size_t(a0)] - sa * sa / len;
        const double vb = pbb[size_t(b1)] - pbb[size_t(b0)] - sb * sb / len;
        if (va <= floorA || vb <= floorB)
            continue;
        r[i] = std::clamp((raw[i] - sa * sb / len) / std::sqrt(va * vb), -1.0, 1.0);
    }
    return r;
}

struct Prepared {
    std::vector<std::vector<double>> a, b;  // smoothed, mean removed
};

}  // namespace

LagEstimate estimateLagOnSignals(const std::vector<std::span<const double>> &reference,
                                 const std::vector<std::span<const double>> &target,
                                 double lagRateHz, const LagOptions &options)
{
    if (reference.empty() || reference.size() != target.size())
        throw std::invalid_argument("lag: one reference and one target signal per channel pair are required");
    if (!(lagRateHz > 0))
        throw std::invalid_argument("lag: the target needs a frame rate (two or more timestamps)");
    const int n = int(reference.front().size()), m = int(target.front().size());
    const int minSamples = options.smoothing ? std::max(options.movingAverageWindow, options.savgolWindow) : 2;
    if (n < minSamples || m < minSamples)
        throw std::invalid_argument("lag: the signals have " + std::to_string(n) + " and " + std::to_string(m) +
                                    " samples; at least " + std::to_string(minSamples) + " are needed");

    Prepared p;
    for (size_t c = 0; c < reference.size(); ++c) {
        if (int(reference[c].size()) != n || int(target[c].size()) != m)
            throw std::invalid_argument("lag: every channel of a track must have the same length");
        auto prepare = [&](std::span<const double> x) {
            std::vector<double> y = options.smoothing ? paperSmoothing(x, options)
                                                      : std::vector<double>(x.begin(), x.end());
            removeMean(y);
            return y;
        };
        p.a.push_back(prepare(reference[c]));
        p.b.push_back(prepare(target[c]));
    }

    const size_t count = size_t(n + m - 1);
    std::vector<double> raw(count, 0.0), ncc(count, 0.0);
    for (size_t c = 0; c < p.a.size(); ++c) {
        const std::vector<double> rc = correlateFull(p.a[c], p.b[c]);
        const std::vector<double> nc = normalisedCurve(p.a[c], p.b[c], rc);
        for (size_t i = 0; i < count; ++i) {
            raw[i] += rc[i];
            ncc[i] += nc[i] / double(p.a.size());
        }
    }

    // Lags the search may pick.
    const int shorter = std::min(n, m);
    const int minOverlap = std::max(1, int(std::ceil(options.minOverlap * shorter)));
    const int maxLag = options.maxLagSeconds > 0 ? int(std::floor(options.maxLagSeconds * lagRateHz + 1e-9))
                                                 : std::numeric_limits<int>::max();
    const bool normalised = options.score == Score::Normalised;
    std::vector<double> score(count, kNaN);  // what the peak is taken on
    for (size_t i = 0; i < count; ++i) {
        const int k = fullCorrelationLag(int(i), m);
        const int overlap = std::min(n, m + k) - std::max(0, k);
        if (std::abs(k) > maxLag || overlap < minOverlap)
            continue;
        score[i] = normalised ? ncc[i] : std::abs(raw[i]);
    }

    size_t peak = count;
    for (size_t i = 0; i < count; ++i)
        if (!std::isnan(score[i]) && (peak == count || score[i] > score[peak]))
            peak = i;  // strict '>': the first of equal values, as numpy.argmax
    if (peak == count)
        throw std::invalid_argument("lag: no lag satisfies the search window and minimum overlap");

    LagEstimate e;
    e.method = options.method;
    if (!normalised) {
        // The DFT's rounding (~1e-16 of the peak) must not decide between near-equal lags or
        // move max_corr: settle the candidates within 1e-9 of the extremes with direct sums.
        auto direct = [&](size_t i) {
            double s = 0.0;
            for (size_t c = 0; c < p.a.size(); ++c)
                s += correlationAtLag(p.a[c], p.b[c], fullCorrelationLag(int(i), m));
            return s;
        };
        const double peakAbs = score[peak];
        double bestAbs = -1.0, bestMax = -std::numeric_limits<double>::infinity();
        double rawMax = -std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < count; ++i)
            if (!std::isnan(score[i]))
                rawMax = std::max(rawMax, raw[i]);
        const double tol = 1e-9 * std::max(peakAbs, std::abs(rawMax));
        for (size_t i = 0; i < count; ++i) {
            if (std::isnan(score[i]))
                continue;
            const bool nearPeak = score[i] >= peakAbs - tol, nearMax = raw[i] >= rawMax - tol;
            if (!nearPeak && !nearMax)
                continue;
            const double v = direct(i);
            raw[i] = v;
            score[i] = std::abs(v);
            if (nearPeak && std::abs(v) > bestAbs) {
                bestAbs = std::abs(v);
                peak = i;
            }
            if (nearMax)
                bestMax = std::max(bestMax, v);
        }
        e.maxCorr = bestMax;
    } else {
        e.maxCorr = ncc[peak];
    }

    e.maxLag = fullCorrelationLag(int(peak), m);
    e.lagSamples = e.maxLag;
    if (options.subSample && peak > 0 && peak + 1 < count && !std::isnan(score[peak - 1]) &&
        !std::isnan(score[peak + 1])) {
        const double l = score[peak - 1], c = score[peak], r = score[peak + 1];
        const double denom = l - 2 * c + r;
        if (denom < 0)
            e.lagSamples += std::clamp(0.5 * (l - r) / denom, -0.5, 0.5);
    }
    e.lagRateHz = lagRateHz;
    e.delaySeconds = std::abs(e.lagSamples) / lagRateHz;
    e.offsetSeconds = e.lagSamples / lagRateHz;
    e.peakNcc = ncc[peak];
    e.referenceSamples = n;
    e.targetSamples = m;

    // Peak over the highest value outside the peak's own lobe (walk down both flanks).
    size_t lo = peak, hi = peak;
    while (lo > 0 && !std::isnan(score[lo - 1]) && score[lo - 1] <= score[lo])
        --lo;
    while (hi + 1 < count && !std::isnan(score[hi + 1]) && score[hi + 1] <= score[hi])
        ++hi;
    double second = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < count; ++i)
        if ((i < lo || i > hi) && !std::isnan(score[i]))
            second = std::max(second, score[i]);
    e.peakRatio = second > 0 ? score[peak] / second : std::numeric_limits<double>::infinity();

    e.curve.firstLag = fullCorrelationLag(0, m);
    e.curve.rateHz = lagRateHz;
    e.curve.values.resize(count);
    for (size_t i = 0; i < count; ++i)
        e.curve.values[i] = std::isnan(score[i]) ? kNaN : (normalised ? ncc[i] : raw[i]);
    return e;
}

namespace {

[[noreturn]] void failOn(const Track &t, const QString &message)
{
    throw FileError(t.source().path, message);
}

// One channel in double precision, AU intensities ("_r", 0-5) divided by 5 as in the paper;
// invalid or missing samples bridged by linear interpolation when asked.
std::vector<double> channelSignal(const Track &t, const QString &name, bool bridge)
{
    const int c = t.channelIndex(name);
    if (c < 0)
        failOn(t, QStringLiteral("no channel '%1' for the lag (the track has %2 channels: %3)")
                      .arg(name)
                      .arg(t.channelCount())
                      .arg(t.channelNames().mid(0, 8).join(QStringLiteral(", ")) +
                           (t.channelCount() > 8 ? QStringLiteral(", ...") : QString())));
    const double scale = name.endsWith(QLatin1String("_r")) ? 1.0 / 5.0 : 1.0;
    const int n = t.sampleCount();
    const float *src = t.channelData(c);
    std::vector<double> x(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        x[size_t(i)] = double(src[i]) * scale;
    if (!bridge)
        return x;
    auto usable = [&](int i) { return t.isValid(i) && !std::isnan(x[size_t(i)]); };
    int previous = -1;
    for (int i = 0; i <= n; ++i) {
        if (i < n && !usable(i))
            continue;
        // fill the gap (previous, i)
        for (int j = previous + 1; j < i; ++j) {
            if (previous < 0)
                x[size_t(j)] = x[size_t(i)];
            else if (i == n)
                x[size_t(j)] = x[size_t(previous)];
            else
                x[size_t(j)] = x[size_t(previous)] +
                               (x[size_t(i)] - x[size_t(previous)]) * double(j - previous) / double(i - previous);
        }
        if (i == n && previous < 0)
            failOn(t, QStringLiteral("channel '%1' has no valid sample").arg(name));
        previous = i;
    }
    return x;
}

// Linear interpolation of x (on the track's timestamps) at start + i / rate, i < count.
std::vector<double> resample(const std::vector<double> &x, const std::vector<double> &time, double rate, int count)
{
    std::vector<double> y(static_cast<size_t>(count));
    size_t j = 0;
    const double start = time.front();
    for (int i = 0; i < count; ++i) {
        const double t = start + double(i) / rate;
        while (j + 1 < time.size() && time[j + 1] <= t)
            ++j;
        if (j + 1 >= time.size() || time[j + 1] <= time[j]) {
            y[size_t(i)] = x[j];
            continue;
        }
        const double f = (t - time[j]) / (time[j + 1] - time[j]);
        y[size_t(i)] = x[j] + (x[j + 1] - x[j]) * std::clamp(f, 0.0, 1.0);
    }
    return y;
}

}  // namespace

LagEstimate estimateLag(const Track &reference, const Track &target, const LagOptions &options)
{
    const double refRate = reference.measuredRate(), targetRate = target.measuredRate();
    if (!(targetRate > 0))
        failOn(target, QStringLiteral("the lag needs at least two samples with increasing timestamps"));
    if (!(refRate > 0))
        failOn(reference, QStringLiteral("the lag needs at least two samples with increasing timestamps"));

    std::vector<std::vector<double>> a, b;
    for (const ChannelPair &pair : options.pairs) {
        a.push_back(channelSignal(reference, pair.reference, options.bridgeInvalid));
        b.push_back(channelSignal(target, pair.target, options.bridgeInvalid));
    }
    double lagRate = targetRate;
    if (options.timeBase == TimeBase::Timestamps) {
        lagRate = options.resampleRateHz > 0 ? options.resampleRateHz : std::max(refRate, targetRate);
        // The grid is sized by the tracks' span and the rate a user chose: bounded before allocating
        // (10 million points, 46 min at 3600 Hz, 2.8 h at 1000 Hz; a few hundred MB for the correlation).
        constexpr double kMaxGridPoints = 1e7;
        auto gridCount = [&](const Track &t) {
            const double n = std::floor((t.endTime() - t.startTime()) * lagRate + 1e-9) + 1;
            if (!(n <= kMaxGridPoints))
                failOn(t, QStringLiteral("%1 s at %2 Hz is %3 grid points, more than the %4 the lag resamples to "
                                         "(lower the rate)")
                              .arg(t.endTime() - t.startTime())
                              .arg(lagRate)
                              .arg(n, 0, 'g', 6)
                              .arg(kMaxGridPoints, 0, 'g', 6));
            return int(n);
        };
        const int na = gridCount(reference), nb = gridCount(target);
        for (size_t c = 0; c < a.size(); ++c) {
            a[c] = resample(a[c], reference.timestamps(), lagRate, na);
            b[c] = resample(b[c], target.timestamps(), lagRate, nb);
        }
    }
    std::vector<std::span<const double>> sa(a.begin(), a.end()), sb(b.begin(), b.end());
    LagEstimate e;
    try {
        e = estimateLagOnSignals(sa, sb, lagRate, options);
    } catch (const std::invalid_argument &error) {
        failOn(target, QString::fromUtf8(error.what()));
    }
    // Index pairing and the grid both start at each track's first timestamp.
    e.offsetSeconds += reference.startTime() - target.startTime();
    e.referenceRateHz = refRate;
    e.targetRateHz = targetRate;
    e.referenceSamples = reference.sampleCount();
    e.targetSamples = target.sampleCount();
    return e;
}

}  // namespace aubs::align
