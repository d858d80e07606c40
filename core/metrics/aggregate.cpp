#include "core/metrics/aggregate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

namespace aubs::metrics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Scores allNaN()
{
    Scores s;
    for (Metric m : kRecordingMetrics)
        setMetricValue(s, m, kNaN);
    s.pearson = kNaN;
    return s;
}

// numpy.quantile's default (linear) on a sorted vector.
double quantile(const std::vector<double> &sorted, double q)
{
    if (sorted.empty())
        return kNaN;
    const double pos = q * double(sorted.size() - 1);
    const size_t lo = size_t(std::floor(pos));
    const size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - double(lo)) * (sorted[hi] - sorted[lo]);
}

void bootstrapInterval(const std::vector<const RecordingMetrics *> &rows, const BootstrapOptions &b, Summary &out)
{
    out.ciLow = allNaN();
    out.ciHigh = allNaN();
    if (b.resamples <= 0 || rows.size() < 2)
        return;
    const size_t n = rows.size();
    std::mt19937_64 rng(b.seed);
    std::uniform_int_distribution<size_t> pick(0, n - 1);
    std::array<std::vector<double>, kRecordingMetrics.size()> means;
    for (auto &v : means)
        v.reserve(size_t(b.resamples));
    std::array<double, kRecordingMetrics.size()> sum{};
    std::array<int, kRecordingMetrics.size()> count{};
    for (int r = 0; r < b.resamples; ++r) {
        sum.fill(0.0);
        count.fill(0);
        for (size_t i = 0; i < n; ++i) {
            const Scores &s = rows[pick(rng)]->overall;
            for (size_t k = 0; k < kRecordingMetrics.size(); ++k) {
                const double v = metricValue(s, kRecordingMetrics[k]);
                if (!std::isnan(v)) {
                    sum[k] += v;
                    ++count[k];
                }
            }
        }
        for (size_t k = 0; k < kRecordingMetrics.size(); ++k)
            if (count[k] > 0)
                means[k].push_back(sum[k] / count[k]);
    }
    for (size_t k = 0; k < kRecordingMetrics.size(); ++k) {
        std::sort(means[k].begin(), means[k].end());
        setMetricValue(out.ciLow, kRecordingMetrics[k], quantile(means[k], (1.0 - b.level) / 2.0));
        setMetricValue(out.ciHigh, kRecordingMetrics[k], quantile(means[k], (1.0 + b.level) / 2.0));
    }
}

}  // namespace

QString metricId(Metric m)
{
    switch (m) {
    case Metric::Rmse: return QStringLiteral("rmse");
    case Metric::Mae: return QStringLiteral("mae");
    case Metric::R2: return QStringLiteral("r2");
    case Metric::Cosine: return QStringLiteral("cosine");
    case Metric::Precision: return QStringLiteral("precision");
    case Metric::Recall: return QStringLiteral("recall");
    }
    return {};
}

QString metricLabel(Metric m)
{
    switch (m) {
    case Metric::Rmse: return QStringLiteral("RMSE");
    case Metric::Mae: return QStringLiteral("MAE");
    case Metric::R2: return QStringLiteral("R²");
    case Metric::Cosine: return QStringLiteral("Cosine");
    case Metric::Precision: return QStringLiteral("Precision");
    case Metric::Recall: return QStringLiteral("Recall");
    }
    return {};
}

double metricValue(const Scores &s, Metric m)
{
    switch (m) {
    case Metric::Rmse: return s.rmse;
    case Metric::Mae: return s.mae;
    case Metric::R2: return s.r2;
    case Metric::Cosine: return s.cosine;
    case Metric::Precision: return s.precision;
    case Metric::Recall: return s.recall;
    }
    return kNaN;
}

void setMetricValue(Scores &s, Metric m, double v)
{
    switch (m) {
    case Metric::Rmse: s.rmse = v; break;
    case Metric::Mae: s.mae = v; break;
    case Metric::R2: s.r2 = v; break;
    case Metric::Cosine: s.cosine = v; break;
    case Metric::Precision: s.precision = v; break;
    case Metric::Recall: s.recall = v; break;
    }
}

bool higherIsBetter(Metric m)
{
    return m != Metric::Rmse && m != Metric::Mae;
}

Summary summarise(const std::vector<const RecordingMetrics *> &rows, const BootstrapOptions &bootstrap)
{
    Summary out;
    out.recordings = int(rows.size());
    out.mean = allNaN();
    out.frameWeighted = allNaN();
    for (const RecordingMetrics *r : rows)
        out.frames += r->frames;
    for (Metric m : kRecordingMetrics) {
        double sum = 0, wsum = 0, weights = 0;
        int count = 0;
        for (const RecordingMetrics *r : rows) {
            const double v = metricValue(r->overall, m);
            if (std::isnan(v))
                continue;
            sum += v;
            ++count;
            wsum += v * r->frames;
            weights += r->frames;
        }
        if (count > 0)
            setMetricValue(out.mean, m, sum / count);
        if (weights > 0)
            setMetricValue(out.frameWeighted, m, wsum / weights);
    }
    out.mean.values = out.frameWeighted.values = out.frames;
    bootstrapInterval(rows, bootstrap, out);
    return out;
}

std::vector<ChannelScores> meanChannelScores(const std::vector<const RecordingMetrics *> &rows)
{
    std::vector<ChannelScores> out;
    std::map<QString, size_t> index;
    std::vector<std::array<std::pair<double, int>, 7>> sums;  // the six metrics and Pearson
    for (const RecordingMetrics *r : rows)
        for (const ChannelScores &c : r->channels) {
            auto [it, added] = index.try_emplace(c.name, out.size());
            if (added) {
                out.push_back({c.name, allNaN()});
                sums.emplace_back();
            }
            auto &s = sums[it->second];
            for (size_t k = 0; k < kRecordingMetrics.size(); ++k) {
                const double v = metricValue(c.scores, kRecordingMetrics[k]);
                if (!std::isnan(v))
                    s[k] = {s[k].first + v, s[k].second + 1};
            }
            if (!std::isnan(c.scores.pearson))
                s[6] = {s[6].first + c.scores.pearson, s[6].second + 1};
            out[it->second].scores.values += c.scores.values;
        }
    for (size_t i = 0; i < out.size(); ++i) {
        for (size_t k = 0; k < kRecordingMetrics.size(); ++k)
            if (sums[i][k].second > 0)
                setMetricValue(out[i].scores, kRecordingMetrics[k], sums[i][k].first / sums[i][k].second);
        if (sums[i][6].second > 0)
            out[i].scores.pearson = sums[i][6].first / sums[i][6].second;
    }
    return out;
}

std::vector<SetSummary> summariseBySet(const std::vector<RecordingMetrics> &rows, const BootstrapOptions &bootstrap)
{
    std::vector<SetSummary> out;
    QStringList order;
    for (const RecordingMetrics &r : rows)
        if (!order.contains(r.predictionSet))
            order << r.predictionSet;
    for (const QString &set : order) {
        std::vector<const RecordingMetrics *> mine;
        for (const RecordingMetrics &r : rows)
            if (r.predictionSet == set)
                mine.push_back(&r);
        SetSummary s;
        s.predictionSet = set;
        s.all = summarise(mine, bootstrap);
        // Groups carry means only: an interval per script of a handful of takes says little.
        const BootstrapOptions none{0, bootstrap.seed, bootstrap.level};
        for (const char *by : {"participant", "volume", "script"}) {
            std::map<QString, std::vector<const RecordingMetrics *>> groups;
            for (const RecordingMetrics *r : mine) {
                const QString v = QLatin1String(by) == QLatin1String("participant") ? r->key.participant
                                  : QLatin1String(by) == QLatin1String("volume")    ? r->key.volume
                                                                                    : r->key.script;
                if (!v.isEmpty())
                    groups[v].push_back(r);
            }
            for (const auto &[value, members] : groups)
                s.groups.push_back({QLatin1String(by), value, summarise(members, none)});
        }
        out.push_back(std::move(s));
    }
    return out;
}

std::vector<LabelSummary> summariseByLabel(const std::vector<RecordingMetrics> &rows)
{
    std::vector<LabelSummary> out;
    QStringList sets;
    for (const RecordingMetrics &r : rows)
        if (!r.labels.empty() && !sets.contains(r.predictionSet))
            sets << r.predictionSet;
    for (const QString &set : sets) {
        std::map<QString, std::vector<const LabelScores *>> byLabel;
        for (const RecordingMetrics &r : rows)
            if (r.predictionSet == set)
                for (const LabelScores &l : r.labels)
                    byLabel[l.label].push_back(&l);
        for (const auto &[label, members] : byLabel) {
            LabelSummary s{set, label, int(members.size()), 0, allNaN()};
            for (const LabelScores *l : members)
                s.frames += l->frames;
            for (Metric m : kRecordingMetrics) {
                double sum = 0;
                int count = 0;
                for (const LabelScores *l : members)
                    if (const double v = metricValue(l->scores, m); !std::isnan(v)) {
                        sum += v;
                        ++count;
                    }
                if (count > 0)
                    setMetricValue(s.mean, m, sum / count);
            }
            s.mean.values = s.frames;
            out.push_back(std::move(s));
        }
    }
    return out;
}

}  // namespace aubs::metrics
