#include "core/annotation/intervals.h"

#include <algorithm>
#include <stdexcept>

namespace aubs::annotation {

IntervalList normalised(IntervalList list)
{
    std::sort(list.begin(), list.end());
    IntervalList out;
    for (const auto &[s, e] : list) {
        if (!(e > s))
            continue;
        if (!out.empty() && s <= out.back().second)
            out.back().second = std::max(out.back().second, e);
        else
            out.emplace_back(s, e);
    }
    return out;
}

IntervalList unite(const IntervalList &a, const IntervalList &b)
{
    IntervalList all = a;
    all.insert(all.end(), b.begin(), b.end());
    return normalised(std::move(all));
}

IntervalList intersect(const IntervalList &a, const IntervalList &b)
{
    IntervalList out;
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const double s = std::max(a[i].first, b[j].first), e = std::min(a[i].second, b[j].second);
        if (e > s)
            out.emplace_back(s, e);
        (a[i].second < b[j].second ? i : j)++;
    }
    return out;
}

IntervalList subtract(const IntervalList &a, const IntervalList &b)
{
    IntervalList out;
    size_t j = 0;
    for (auto [s, e] : a) {
        while (j < b.size() && b[j].second <= s)
            ++j;
        for (size_t k = j; k < b.size() && b[k].first < e; ++k) {
            if (b[k].first > s)
                out.emplace_back(s, b[k].first);
            s = std::max(s, b[k].second);
        }
        if (e > s)
            out.emplace_back(s, e);
    }
    return out;
}

double totalDuration(const IntervalList &list)
{
    double sum = 0;
    for (const auto &[s, e] : list)
        sum += e - s;
    return sum;
}

LabelSelection parseSelection(const QString &text)
{
    const qsizetype colon = text.indexOf(QLatin1Char(':'));
    if (colon < 0)
        return {text, {}};
    QStringList labels = text.mid(colon + 1).split(QLatin1Char(','), Qt::SkipEmptyParts);
    for (QString &l : labels)
        l = l.trimmed();
    return {text.left(colon), labels};
}

IntervalList intervalsOf(const AnnotationSet &set, const LabelSelection &selection)
{
    const Tier *t = set.tier(selection.tier);
    if (!t)
        throw std::invalid_argument("no tier named '" + selection.tier.toStdString() + "'");
    IntervalList list;
    for (const Annotation &a : t->annotations())
        if (selection.labels.isEmpty() || selection.labels.contains(a.label))
            list.emplace_back(a.start, a.end);
    return normalised(std::move(list));
}

IntervalList evaluationWindows(const AnnotationSet &set, const std::vector<LabelSelection> &include,
                               const std::vector<LabelSelection> &exclude, double spanStart, double spanEnd)
{
    const IntervalList span = normalised({{spanStart, spanEnd}});
    IntervalList in;
    if (include.empty())
        in = span;
    for (const LabelSelection &s : include)
        in = unite(in, intervalsOf(set, s));
    IntervalList out;
    for (const LabelSelection &s : exclude)
        out = unite(out, intervalsOf(set, s));
    return subtract(intersect(in, span), out);
}

IntervalList runsToIntervals(const std::vector<double> &times, const std::vector<uint8_t> &mask, double period)
{
    IntervalList out;
    const size_t n = std::min(times.size(), mask.size());
    for (size_t i = 0; i < n; ++i) {
        if (!mask[i])
            continue;
        size_t j = i;
        while (j + 1 < n && mask[j + 1] && times[j + 1] - times[j] <= 1.5 * period)
            ++j;
        double end = times[j] + period;
        if (j + 1 < n)
            end = std::min(end, times[j + 1]);
        out.emplace_back(times[i], end);
        i = j;
    }
    return normalised(std::move(out));
}

double samplePeriod(const Track &track)
{
    return 1.0 / track.frameRate();
}

std::vector<uint8_t> coverage(const std::vector<double> &times, const IntervalList &intervals)
{
    std::vector<uint8_t> mask(times.size(), 0);
    for (const auto &[s, e] : intervals) {
        const auto first = std::lower_bound(times.begin(), times.end(), s);
        const auto last = std::lower_bound(first, times.end(), e);
        std::fill(mask.begin() + (first - times.begin()), mask.begin() + (last - times.begin()), uint8_t(1));
    }
    return mask;
}

}  // namespace aubs::annotation
