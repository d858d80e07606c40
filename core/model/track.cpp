#include "core/model/track.h"

#include <algorithm>
#include <stdexcept>

namespace aubs {

Track::Track(QStringList channelNames, ChannelMatrix values, std::vector<double> timestamps,
             double nominalRateHz, TrackKind kind)
    : m_names(std::move(channelNames)),
      m_values(std::move(values)),
      m_timestamps(std::move(timestamps)),
      m_valid(size_t(m_values.rows()), 1),
      m_nominalRate(nominalRateHz),
      m_kind(kind)
{
    if (m_values.cols() != m_names.size())
        throw std::invalid_argument("Track: channel names and value columns differ in number");
    if (m_timestamps.size() != size_t(m_values.rows()))
        throw std::invalid_argument("Track: one timestamp per sample is required");
}

int Track::channelIndex(const QString &name) const
{
    return int(m_names.indexOf(name));
}

double Track::duration() const
{
    if (isEmpty())
        return 0.0;
    const double period = m_nominalRate > 0 ? 1.0 / m_nominalRate : 0.0;
    return m_timestamps.back() - m_timestamps.front() + period;
}

double Track::measuredRate() const
{
    if (m_timestamps.size() < 2)
        return 0.0;
    const double span = m_timestamps.back() - m_timestamps.front();
    return span > 0 ? double(m_timestamps.size() - 1) / span : 0.0;
}

double Track::frameRate() const
{
    if (m_nominalRate > 0)
        return m_nominalRate;
    const double measured = measuredRate();
    return measured > 0 ? measured : kFallbackFrameRateHz;
}

int Track::sampleAtOrBefore(double t) const
{
    if (m_timestamps.empty())
        return -1;
    auto it = std::upper_bound(m_timestamps.begin(), m_timestamps.end(), t);
    if (it == m_timestamps.begin())
        return 0;
    return int(it - m_timestamps.begin()) - 1;
}

int Track::nearestSample(double t) const
{
    const int i = sampleAtOrBefore(t);
    if (i < 0 || i + 1 >= int(m_timestamps.size()))
        return i;
    return (t - m_timestamps[size_t(i)] <= m_timestamps[size_t(i) + 1] - t) ? i : i + 1;
}

int Track::invalidCount() const
{
    return int(std::count(m_valid.begin(), m_valid.end(), uint8_t(0)));
}

std::vector<std::pair<int, int>> Track::invalidSpans() const
{
    std::vector<std::pair<int, int>> spans;
    const int n = int(m_valid.size());
    for (int i = 0; i < n; ++i) {
        if (m_valid[size_t(i)])
            continue;
        int j = i;
        while (j + 1 < n && !m_valid[size_t(j) + 1])
            ++j;
        spans.emplace_back(i, j);
        i = j;
    }
    return spans;
}

Track Track::selectChannels(const QStringList &names) const
{
    ChannelMatrix out(m_values.rows(), names.size());
    for (int c = 0; c < names.size(); ++c) {
        const int src = channelIndex(names[c]);
        if (src < 0)
            throw std::invalid_argument("Track::selectChannels: no channel " + names[c].toStdString());
        out.col(c) = m_values.col(src);
    }
    Track t(names, std::move(out), m_timestamps, m_nominalRate, m_kind);
    t.m_valid = m_valid;
    t.m_source = m_source;
    return t;
}

std::vector<double> regularTimestamps(int samples, double rateHz, double start)
{
    std::vector<double> t(size_t(std::max(samples, 0)));
    for (size_t i = 0; i < t.size(); ++i)
        t[i] = start + double(i) / rateHz;
    return t;
}

}  // namespace aubs
