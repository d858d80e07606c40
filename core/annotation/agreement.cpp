#include "core/annotation/agreement.h"

#include "core/annotation/facs.h"
#include "core/io/file_error.h"

#include <QCoreApplication>

#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aubs::annotation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio(double num, double den)
{
    return den > 0 ? num / den : kNaN;
}

// AU labels folded by number so "AU12", "12" and "AU12C" compare equal.
QString labelKey(const QString &label)
{
    const auto n = facs::auNumber(label);
    return n ? facs::auLabel(*n) : label;
}

IntervalList intervalsWithKey(const Tier &tier, const QString &key)
{
    IntervalList list;
    for (const Annotation &a : tier.annotations())
        if (labelKey(a.label) == key)
            list.emplace_back(a.start, a.end);
    return normalised(std::move(list));
}

QJsonValue number(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

}  // namespace

double FrameAgreement::kappa() const
{
    const double n = frames();
    if (n == 0)
        return kNaN;
    const double a = bothPresent, b = onlyReference, c = onlyOther, d = bothAbsent;
    const double po = (a + d) / n;
    const double pe = ((a + b) * (a + c) + (c + d) * (b + d)) / (n * n);
    return pe >= 1.0 ? kNaN : (po - pe) / (1.0 - pe);
}

double FrameAgreement::precision() const
{
    return ratio(bothPresent, bothPresent + onlyOther);
}

double FrameAgreement::recall() const
{
    return ratio(bothPresent, bothPresent + onlyReference);
}

double FrameAgreement::f1() const
{
    return ratio(2.0 * bothPresent, 2.0 * bothPresent + onlyReference + onlyOther);
}

FrameAgreement frameAgreement(const std::vector<uint8_t> &reference, const std::vector<uint8_t> &other)
{
    if (reference.size() != other.size())
        throw std::invalid_argument("frame agreement needs two masks of the same length");
    FrameAgreement f;
    for (size_t i = 0; i < reference.size(); ++i) {
        const bool r = reference[i] != 0, o = other[i] != 0;
        (r ? (o ? f.bothPresent : f.onlyReference) : (o ? f.onlyOther : f.bothAbsent))++;
    }
    return f;
}

EventAgreement eventAgreement(const IntervalList &reference, const IntervalList &other)
{
    struct Pair {
        double overlap;
        size_t r, o;
    };
    std::vector<Pair> pairs;
    size_t first = 0;
    for (size_t r = 0; r < reference.size(); ++r) {
        // Both lists are sorted and disjoint: skip the other events that end before this one.
        while (first < other.size() && other[first].second <= reference[r].first)
            ++first;
        for (size_t o = first; o < other.size() && other[o].first < reference[r].second; ++o) {
            const double ov = std::min(reference[r].second, other[o].second) - std::max(reference[r].first, other[o].first);
            if (ov > 0)
                pairs.push_back({ov, r, o});
        }
    }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair &x, const Pair &y) { return x.overlap > y.overlap; });
    std::vector<uint8_t> usedR(reference.size(), 0), usedO(other.size(), 0);
    EventAgreement e;
    e.referenceEvents = int(reference.size());
    e.otherEvents = int(other.size());
    for (const Pair &p : pairs) {
        if (usedR[p.r] || usedO[p.o])
            continue;
        usedR[p.r] = usedO[p.o] = 1;
        const double onset = other[p.o].first - reference[p.r].first;
        const double offset = other[p.o].second - reference[p.r].second;
        ++e.matched;
        e.meanOnsetError += onset;
        e.meanOffsetError += offset;
        e.meanAbsOnsetError += std::fabs(onset);
        e.meanAbsOffsetError += std::fabs(offset);
    }
    for (double *v : {&e.meanOnsetError, &e.meanOffsetError, &e.meanAbsOnsetError, &e.meanAbsOffsetError})
        *v = e.matched > 0 ? *v / e.matched : kNaN;
    return e;
}

AgreementReport agreeWithOpenFace(const Tier &coding, const Track &openFace, const OpenFaceAgreementOptions &options)
{
    AgreementReport report;
    report.reference = coding.name;
    report.other = openFace.source().path.isEmpty() ? QStringLiteral("OpenFace") : openFace.source().path;
    std::vector<double> validTimes;
    std::vector<int> validIndex;
    for (int i = 0; i < openFace.sampleCount(); ++i) {
        if (!openFace.isValid(i)) {
            ++report.excludedFrames;
            continue;
        }
        validTimes.push_back(openFace.timeAt(i));
        validIndex.push_back(i);
    }
    report.frames = int(validTimes.size());
    const QString suffix = options.intensityThreshold ? QStringLiteral("_r") : QStringLiteral("_c");
    const double threshold = options.intensityThreshold.value_or(0.5);
    for (const facs::ActionUnit &au : facs::actionUnits()) {
        const int c = openFace.channelIndex(facs::openFaceName(au.number) + suffix);
        if (c < 0)
            continue;
        const QString key = facs::auLabel(au.number);
        // OpenFace's side on all samples (invalid ones absent, so they break events) ...
        std::vector<uint8_t> present(size_t(openFace.sampleCount()), 0);
        for (int i = 0; i < openFace.sampleCount(); ++i)
            present[size_t(i)] = openFace.isValid(i) && openFace.value(i, c) >= threshold;
        // ... and both sides on the valid samples only, for the frame table.
        std::vector<uint8_t> other(validIndex.size());
        for (size_t k = 0; k < validIndex.size(); ++k)
            other[k] = present[size_t(validIndex[k])];
        const IntervalList coded = intervalsWithKey(coding, key);
        LabelAgreement l;
        l.label = key;
        l.frames = frameAgreement(coverage(validTimes, coded), other);
        l.events = eventAgreement(coded, runsToIntervals(openFace.timestamps(), present, samplePeriod(openFace)));
        report.labels.push_back(l);
    }
    if (report.labels.empty())
        throw std::invalid_argument(("the OpenFace track has no AUxx" + suffix + " channels").toStdString());
    return report;
}

AgreementReport agreeBetweenCoders(const Tier &reference, const Tier &other, double rate)
{
    if (!(rate > 0))
        throw std::invalid_argument("the frame rate must be positive");
    AgreementReport report;
    report.reference = reference.name;
    report.other = other.name;
    double from = std::numeric_limits<double>::infinity(), to = -from;
    QStringList keys;
    for (const Tier *t : {&reference, &other})
        for (const Annotation &a : t->annotations()) {
            from = std::min(from, a.start);
            to = std::max(to, a.end);
            if (const QString k = labelKey(a.label); !keys.contains(k))
                keys.append(k);
        }
    if (keys.isEmpty())
        return report;
    // AUs in number order, then the other labels in order of appearance.
    std::stable_sort(keys.begin(), keys.end(), [](const QString &a, const QString &b) {
        const auto na = facs::auNumber(a), nb = facs::auNumber(b);
        return na && nb ? *na < *nb : na.has_value() && !nb.has_value();
    });
    // The grid is sized by the codings' extent and the rate: bounded before allocating (10
    // million frames are 3.9 days at 30 fps, about 250 MB of grid and coverage).
    constexpr double kMaxFrames = 1e7;
    if (!(std::ceil(to * rate) - std::floor(from * rate) <= kMaxFrames))
        throw std::invalid_argument(QStringLiteral("the codings span %1 to %2 s; at %3 Hz that is more than the %4 frames "
                                                   "an agreement compares (lower --rate)")
                                        .arg(from)
                                        .arg(to)
                                        .arg(rate)
                                        .arg(kMaxFrames, 0, 'g', 6)
                                        .toStdString());
    const qint64 firstFrame = qint64(std::floor(from * rate));
    const qint64 lastFrame = qint64(std::ceil(to * rate));  // exclusive
    std::vector<double> centres;
    for (qint64 i = firstFrame; i < lastFrame; ++i)
        centres.push_back((double(i) + 0.5) / rate);
    report.frames = int(centres.size());
    for (const QString &key : keys) {
        const IntervalList r = intervalsWithKey(reference, key), o = intervalsWithKey(other, key);
        LabelAgreement l;
        l.label = key;
        l.frames = frameAgreement(coverage(centres, r), coverage(centres, o));
        l.events = eventAgreement(r, o);
        report.labels.push_back(l);
    }
    return report;
}

QJsonObject AgreementReport::toJson() const
{
    QJsonArray list;
    for (const LabelAgreement &l : labels) {
        const FrameAgreement &f = l.frames;
        const EventAgreement &e = l.events;
        QJsonObject o{{QStringLiteral("label"), l.label},
                      {QStringLiteral("kappa"), number(f.kappa())},
                      {QStringLiteral("precision"), number(f.precision())},
                      {QStringLiteral("recall"), number(f.recall())},
                      {QStringLiteral("f1"), number(f.f1())},
                      {QStringLiteral("bothPresent"), f.bothPresent},
                      {QStringLiteral("onlyReference"), f.onlyReference},
                      {QStringLiteral("onlyOther"), f.onlyOther},
                      {QStringLiteral("bothAbsent"), f.bothAbsent},
                      {QStringLiteral("referenceEvents"), e.referenceEvents},
                      {QStringLiteral("otherEvents"), e.otherEvents},
                      {QStringLiteral("matchedEvents"), e.matched},
                      {QStringLiteral("meanAbsOnsetError"), number(e.meanAbsOnsetError)},
                      {QStringLiteral("meanAbsOffsetError"), number(e.meanAbsOffsetError)},
                      {QStringLiteral("meanOnsetError"), number(e.meanOnsetError)},
                      {QStringLiteral("meanOffsetError"), number(e.meanOffsetError)}};
        if (const auto n = facs::auNumber(l.label))
            o.insert(QStringLiteral("name"), QString::fromLatin1(facs::actionUnit(*n)->name));
        list.append(o);
    }
    return {{QStringLiteral("reference"), reference},
            {QStringLiteral("other"), other},
            {QStringLiteral("frames"), frames},
            {QStringLiteral("excludedFrames"), excludedFrames},
            {QStringLiteral("labels"), list}};
}

AgreementReport agreementFromJson(const QJsonObject &o, const QString &path)
{
    if (!o.value(QStringLiteral("labels")).isArray() || !o.value(QStringLiteral("frames")).isDouble())
        throw FileError(path, QCoreApplication::translate("aubs", "not an `aubs agree --json` output (expected \"frames\" and a \"labels\" array)"));
    AgreementReport r;
    r.reference = o.value(QStringLiteral("reference")).toString();
    r.other = o.value(QStringLiteral("other")).toString();
    r.frames = o.value(QStringLiteral("frames")).toInt();
    r.excludedFrames = o.value(QStringLiteral("excludedFrames")).toInt();
    const auto real = [](const QJsonValue &v) { return v.isDouble() ? v.toDouble() : std::numeric_limits<double>::quiet_NaN(); };
    for (const QJsonValue &v : o.value(QStringLiteral("labels")).toArray()) {
        const QJsonObject l = v.toObject();
        LabelAgreement a;
        a.label = l.value(QStringLiteral("label")).toString();
        a.frames = {l.value(QStringLiteral("bothPresent")).toInt(), l.value(QStringLiteral("onlyReference")).toInt(),
                    l.value(QStringLiteral("onlyOther")).toInt(), l.value(QStringLiteral("bothAbsent")).toInt()};
        a.events = {l.value(QStringLiteral("referenceEvents")).toInt(), l.value(QStringLiteral("otherEvents")).toInt(),
                    l.value(QStringLiteral("matchedEvents")).toInt(), real(l.value(QStringLiteral("meanAbsOnsetError"))),
                    real(l.value(QStringLiteral("meanAbsOffsetError"))), real(l.value(QStringLiteral("meanOnsetError"))),
                    real(l.value(QStringLiteral("meanOffsetError")))};
        r.labels.push_back(a);
    }
    return r;
}

}  // namespace aubs::annotation
