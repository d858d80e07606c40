#include "core/metrics/metrics_result.h"

#include "core/io/atomic_write.h"
#include "core/io/csv_table.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <algorithm>
#include <cmath>
#include <limits>

namespace aubs::metrics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::metrics)
};

QJsonValue number(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

double numberFrom(const QJsonValue &v)
{
    return v.isDouble() ? v.toDouble() : kNaN;
}

QJsonObject scoresJson(const Scores &s, bool withPearson)
{
    QJsonObject o;
    for (Metric m : kRecordingMetrics)
        o.insert(metricId(m), number(metricValue(s, m)));
    if (withPearson)
        o.insert(QStringLiteral("pearson"), number(s.pearson));
    return o;
}

Scores scoresFrom(const QJsonObject &o)
{
    Scores s;
    for (Metric m : kRecordingMetrics)
        setMetricValue(s, m, numberFrom(o.value(metricId(m))));
    s.pearson = numberFrom(o.value(QStringLiteral("pearson")));
    return s;
}

QJsonObject summaryJson(const Summary &s)
{
    QJsonObject o;
    o.insert(QStringLiteral("recordings"), s.recordings);
    o.insert(QStringLiteral("frames"), double(s.frames));
    o.insert(QStringLiteral("mean"), scoresJson(s.mean, false));
    o.insert(QStringLiteral("frame_weighted"), scoresJson(s.frameWeighted, false));
    o.insert(QStringLiteral("ci_low"), scoresJson(s.ciLow, false));
    o.insert(QStringLiteral("ci_high"), scoresJson(s.ciHigh, false));
    return o;
}

QJsonArray strings(const QStringList &l)
{
    return QJsonArray::fromStringList(l);
}

QStringList stringsFrom(const QJsonValue &v)
{
    QStringList out;
    for (const QJsonValue &e : v.toArray())
        out << e.toString();
    return out;
}

// The per-recording columns shared by JSON and CSV, in CSV order.
const QStringList &csvColumns()
{
    static const QStringList cols = {
        QStringLiteral("key"), QStringLiteral("participant"), QStringLiteral("volume"), QStringLiteral("script"),
        QStringLiteral("prediction"), QStringLiteral("frames"), QStringLiteral("ground_truth_frames"),
        QStringLiteral("prediction_frames"), QStringLiteral("dropped_invalid"), QStringLiteral("rmse"),
        QStringLiteral("mae"), QStringLiteral("r2"), QStringLiteral("cosine"), QStringLiteral("precision"),
        QStringLiteral("recall"), QStringLiteral("ground_truth_file"), QStringLiteral("prediction_file")};
    return cols;
}

}  // namespace

void MetricsResult::takePairingReport(const Pairing &p)
{
    predictionSets = p.predictionSets;
    unpairedGroundTruth = p.unpairedGroundTruth;
    unpairedPredictions = p.unpairedPredictions;
    unmatchedNames = p.unmatchedNames;
    duplicateKeys = p.duplicateKeys;
}

void MetricsResult::sortRecordings()
{
    std::stable_sort(recordings.begin(), recordings.end(), [this](const RecordingMetrics &a, const RecordingMetrics &b) {
        if (a.key.text != b.key.text)
            return a.key.text < b.key.text;
        return predictionSets.indexOf(a.predictionSet) < predictionSets.indexOf(b.predictionSet);
    });
}

QJsonObject settingsJson(const MetricOptions &options, const BootstrapOptions &bootstrap)
{
    QJsonObject s;
    const AlignOptions &a = options.align;
    s.insert(QStringLiteral("mode"), modeName(a.mode));
    s.insert(QStringLiteral("activation_threshold"), options.activation.threshold);
    s.insert(QStringLiteral("skip_invalid"), a.skipInvalid);
    s.insert(QStringLiteral("prediction_offset"), a.predictionOffset);
    s.insert(QStringLiteral("time_range"),
             a.timeRange ? QJsonValue(QJsonArray{a.timeRange->start, a.timeRange->end}) : QJsonValue());
    QJsonArray intervals;
    for (const Interval &iv : a.intervals)
        intervals.append(QJsonArray{iv.start, iv.end});
    s.insert(QStringLiteral("intervals"), intervals);
    s.insert(QStringLiteral("channels"), a.channels.isEmpty() ? QJsonValue(QStringLiteral("arkit52")) : QJsonValue(strings(a.channels)));
    s.insert(QStringLiteral("bootstrap"), QJsonObject{{QStringLiteral("resamples"), bootstrap.resamples},
                                                      {QStringLiteral("seed"), QString::number(bootstrap.seed)},
                                                      {QStringLiteral("level"), bootstrap.level}});
    return s;
}

QJsonObject toJson(const MetricsResult &r, const std::vector<SetSummary> &summaries, bool withShapes)
{
    QJsonObject root;
    root.insert(QStringLiteral("tool"), QStringLiteral("aubs metrics"));
    root.insert(QStringLiteral("version"), QStringLiteral(AUBS_VERSION));
    root.insert(QStringLiteral("settings"), r.settings);
    root.insert(QStringLiteral("prediction_sets"), strings(r.predictionSets));
    QJsonArray recs;
    for (const RecordingMetrics &m : r.recordings) {
        QJsonObject o = scoresJson(m.overall, false);
        o.insert(QStringLiteral("key"), m.key.text);
        o.insert(QStringLiteral("participant"), m.key.participant);
        o.insert(QStringLiteral("volume"), m.key.volume);
        o.insert(QStringLiteral("script"), m.key.script);
        o.insert(QStringLiteral("prediction"), m.predictionSet);
        o.insert(QStringLiteral("frames"), m.frames);
        o.insert(QStringLiteral("ground_truth_frames"), m.groundTruthFrames);
        o.insert(QStringLiteral("prediction_frames"), m.predictionFrames);
        o.insert(QStringLiteral("dropped_invalid"), m.droppedInvalid);
        o.insert(QStringLiteral("ground_truth_file"), m.groundTruthPath);
        o.insert(QStringLiteral("prediction_file"), m.predictionPath);
        o.insert(QStringLiteral("missing_channels"), strings(m.missingChannels));
        if (withShapes) {
            QJsonArray shapes;
            for (const ChannelScores &c : m.channels) {
                QJsonObject s = scoresJson(c.scores, true);
                s.insert(QStringLiteral("name"), c.name);
                shapes.append(s);
            }
            o.insert(QStringLiteral("shapes"), shapes);
        }
        if (!m.labels.empty()) {
            QJsonArray labels;
            for (const LabelScores &l : m.labels) {
                QJsonObject lo = scoresJson(l.scores, false);
                lo.insert(QStringLiteral("label"), l.label);
                lo.insert(QStringLiteral("frames"), l.frames);
                labels.append(lo);
            }
            o.insert(QStringLiteral("labels"), labels);
        }
        recs.append(o);
    }
    root.insert(QStringLiteral("recordings"), recs);

    QJsonArray summary;
    QJsonObject means;
    for (const SetSummary &s : summaries) {
        QJsonObject o = summaryJson(s.all);
        o.insert(QStringLiteral("prediction"), s.predictionSet);
        QJsonArray groups;
        for (const GroupSummary &g : s.groups) {
            QJsonObject go = summaryJson(g.summary);
            go.remove(QStringLiteral("ci_low"));
            go.remove(QStringLiteral("ci_high"));
            go.insert(QStringLiteral("by"), g.by);
            go.insert(QStringLiteral("value"), g.value);
            groups.append(go);
        }
        o.insert(QStringLiteral("groups"), groups);
        summary.append(o);
        means.insert(s.predictionSet, scoresJson(s.all.mean, false));
    }
    root.insert(QStringLiteral("mean"), summaries.size() == 1 ? scoresJson(summaries.front().all.mean, false) : means);
    root.insert(QStringLiteral("summary"), summary);
    // Per annotation label (when windows were attached): derived from the recordings, so a
    // merge of shards gets the same table.
    QJsonArray labels;
    for (const LabelSummary &l : summariseByLabel(r.recordings)) {
        QJsonObject o = scoresJson(l.mean, false);
        o.insert(QStringLiteral("prediction"), l.predictionSet);
        o.insert(QStringLiteral("label"), l.label);
        o.insert(QStringLiteral("recordings"), l.recordings);
        o.insert(QStringLiteral("frames"), double(l.frames));
        labels.append(o);
    }
    if (!labels.isEmpty())
        root.insert(QStringLiteral("labels"), labels);

    QJsonObject unpaired;
    unpaired.insert(QStringLiteral("ground_truth"), strings(r.unpairedGroundTruth));
    QJsonObject preds;
    for (int i = 0; i < r.predictionSets.size(); ++i)
        preds.insert(r.predictionSets[i], strings(r.unpairedPredictions.size() > size_t(i) ? r.unpairedPredictions[size_t(i)] : QStringList()));
    unpaired.insert(QStringLiteral("predictions"), preds);
    unpaired.insert(QStringLiteral("unmatched_names"), strings(r.unmatchedNames));
    unpaired.insert(QStringLiteral("duplicate_keys"), strings(r.duplicateKeys));
    root.insert(QStringLiteral("unpaired"), unpaired);
    QJsonArray failures;
    for (const FileFailure &f : r.failures)
        failures.append(QJsonObject{{QStringLiteral("path"), f.path}, {QStringLiteral("message"), f.message}});
    root.insert(QStringLiteral("failures"), failures);
    return root;
}

MetricsResult fromJson(const QJsonObject &root, const QString &path)
{
    if (root.value(QStringLiteral("tool")).toString() != QLatin1String("aubs metrics") ||
        !root.value(QStringLiteral("recordings")).isArray())
        throw FileError(path, Text::tr("not an `aubs metrics --json` output (expected \"tool\": \"aubs metrics\" and a \"recordings\" array)"));
    MetricsResult r;
    r.settings = root.value(QStringLiteral("settings")).toObject();
    r.predictionSets = stringsFrom(root.value(QStringLiteral("prediction_sets")));
    const QJsonArray recs = root.value(QStringLiteral("recordings")).toArray();
    for (int i = 0; i < recs.size(); ++i) {
        const QJsonObject o = recs[i].toObject();
        RecordingMetrics m;
        m.key.text = o.value(QStringLiteral("key")).toString();
        if (m.key.text.isEmpty())
            throw FileError(path, Text::tr("recordings[%1] has no \"key\"").arg(i));
        m.key.participant = o.value(QStringLiteral("participant")).toString();
        m.key.volume = o.value(QStringLiteral("volume")).toString();
        m.key.script = o.value(QStringLiteral("script")).toString();
        m.predictionSet = o.value(QStringLiteral("prediction")).toString();
        m.frames = o.value(QStringLiteral("frames")).toInt();
        m.groundTruthFrames = o.value(QStringLiteral("ground_truth_frames")).toInt();
        m.predictionFrames = o.value(QStringLiteral("prediction_frames")).toInt();
        m.droppedInvalid = o.value(QStringLiteral("dropped_invalid")).toInt();
        m.groundTruthPath = o.value(QStringLiteral("ground_truth_file")).toString();
        m.predictionPath = o.value(QStringLiteral("prediction_file")).toString();
        m.missingChannels = stringsFrom(o.value(QStringLiteral("missing_channels")));
        m.overall = scoresFrom(o);
        m.overall.values = qint64(m.frames) * 52;
        for (const QJsonValue &sv : o.value(QStringLiteral("shapes")).toArray()) {
            const QJsonObject so = sv.toObject();
            m.channels.push_back({so.value(QStringLiteral("name")).toString(), scoresFrom(so)});
        }
        for (const QJsonValue &lv : o.value(QStringLiteral("labels")).toArray()) {
            const QJsonObject lo = lv.toObject();
            m.labels.push_back({lo.value(QStringLiteral("label")).toString(), lo.value(QStringLiteral("frames")).toInt(), scoresFrom(lo)});
        }
        r.recordings.push_back(std::move(m));
    }
    const QJsonObject unpaired = root.value(QStringLiteral("unpaired")).toObject();
    r.unpairedGroundTruth = stringsFrom(unpaired.value(QStringLiteral("ground_truth")));
    const QJsonObject preds = unpaired.value(QStringLiteral("predictions")).toObject();
    for (const QString &set : r.predictionSets)
        r.unpairedPredictions.push_back(stringsFrom(preds.value(set)));
    r.unmatchedNames = stringsFrom(unpaired.value(QStringLiteral("unmatched_names")));
    r.duplicateKeys = stringsFrom(unpaired.value(QStringLiteral("duplicate_keys")));
    for (const QJsonValue &f : root.value(QStringLiteral("failures")).toArray())
        r.failures.push_back({f.toObject().value(QStringLiteral("path")).toString(),
                              f.toObject().value(QStringLiteral("message")).toString()});
    return r;
}

QString toCsv(const MetricsResult &r)
{
    QString out = csvRecord(csvColumns());
    for (const RecordingMetrics &m : r.recordings) {
        QStringList f = {m.key.text, m.key.participant, m.key.volume, m.key.script, m.predictionSet,
                         QString::number(m.frames), QString::number(m.groundTruthFrames),
                         QString::number(m.predictionFrames), QString::number(m.droppedInvalid)};
        for (Metric k : kRecordingMetrics)
            f << csvNumber(metricValue(m.overall, k));
        f << m.groundTruthPath << m.predictionPath;
        out += csvRecord(f);
    }
    return out;
}

MetricsResult fromCsv(const QByteArray &text, const QString &path)
{
    if (text.trimmed().isEmpty())
        throw FileError(path, Text::tr("empty file; expected the CSV header of `aubs metrics --out FILE.csv`"), 1);
    const CsvTable table = parseCsvTable(text, path);
    std::vector<int> col;
    for (const QString &c : csvColumns()) {
        const int i = table.column(c);
        if (i < 0)
            throw FileError(path, Text::tr("missing column '%1' (expected the header of `aubs metrics --out FILE.csv`)").arg(c), 1);
        col.push_back(i);
    }
    MetricsResult r;
    for (size_t row = 0; row < table.rows.size(); ++row) {
        const QStringList &f = table.rows[row];
        const qint64 ln = table.lines[row];
        if (f.size() < table.header.size())
            throw FileError(path, Text::tr("%1 fields, expected %2").arg(f.size()).arg(table.header.size()), ln);
        auto at = [&](int k) { return f[col[size_t(k)]]; };
        auto integer = [&](int k) {
            bool ok = false;
            const int v = at(k).toInt(&ok);
            if (!ok)
                throw FileError(path, Text::tr("'%1' is not a whole number (column %2)").arg(at(k), csvColumns()[k]), ln, col[size_t(k)] + 1);
            return v;
        };
        RecordingMetrics m;
        m.key = {at(0), at(1), at(2), at(3)};
        m.predictionSet = at(4);
        m.frames = integer(5);
        m.groundTruthFrames = integer(6);
        m.predictionFrames = integer(7);
        m.droppedInvalid = integer(8);
        for (size_t k = 0; k < kRecordingMetrics.size(); ++k) {
            const QString v = at(9 + int(k));
            bool ok = true;
            const double d = v.isEmpty() ? kNaN : v.toDouble(&ok);
            if (!ok)
                throw FileError(path, Text::tr("'%1' is not a number (column %2)").arg(v, csvColumns()[9 + int(k)]), ln, col[9 + k] + 1);
            setMetricValue(m.overall, kRecordingMetrics[k], d);
        }
        m.overall.pearson = kNaN;
        m.groundTruthPath = at(15);
        m.predictionPath = at(16);
        if (!r.predictionSets.contains(m.predictionSet))
            r.predictionSets << m.predictionSet;
        r.recordings.push_back(std::move(m));
    }
    r.unpairedPredictions.resize(size_t(r.predictionSets.size()));
    return r;
}

BootstrapOptions bootstrapFromSettings(const QJsonObject &settings)
{
    BootstrapOptions b;
    const QJsonObject o = settings.value(QStringLiteral("bootstrap")).toObject();
    b.resamples = o.value(QStringLiteral("resamples")).toInt(b.resamples);
    if (o.contains(QStringLiteral("seed")))  // a string: JSON numbers cannot hold every 64-bit seed
        b.seed = o.value(QStringLiteral("seed")).toString().toULongLong();
    b.level = o.value(QStringLiteral("level")).toDouble(b.level);
    return b;
}

void writeResultFile(const QString &path, const MetricsResult &result, const std::vector<SetSummary> &summaries,
                     bool withShapes)
{
    writeFileAtomically(path, path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)
                                  ? QJsonDocument(toJson(result, summaries, withShapes)).toJson(QJsonDocument::Indented)
                                  : toCsv(result).toUtf8());
}

QString formatTable(const MetricsResult &result, const std::vector<SetSummary> &summaries)
{
    auto cell = [](double v) { return std::isfinite(v) ? QString::number(v, 'f', 4) : QStringLiteral("-"); };
    QString out;
    const bool several = result.predictionSets.size() > 1;
    int keyWidth = 4;
    for (const RecordingMetrics &m : result.recordings)
        keyWidth = std::max(keyWidth, int(m.key.text.size()));
    auto header = [&](const QString &first) {
        QString h = QStringLiteral("%1 ").arg(first, -keyWidth);
        if (several)
            h += QStringLiteral("%1 ").arg(Text::tr("prediction"), -16);
        h += QStringLiteral("%1").arg(Text::tr("frames"), 7);
        for (Metric m : kRecordingMetrics)
            h += QStringLiteral(" %1").arg(metricLabel(m), 9);
        return h + QLatin1Char('\n');
    };
    out += header(Text::tr("key"));
    for (const RecordingMetrics &m : result.recordings) {
        QString line = QStringLiteral("%1 ").arg(m.key.text, -keyWidth);
        if (several)
            line += QStringLiteral("%1 ").arg(m.predictionSet.left(16), -16);
        line += QStringLiteral("%1").arg(m.frames, 7);
        for (Metric k : kRecordingMetrics)
            line += QStringLiteral(" %1").arg(cell(metricValue(m.overall, k)), 9);
        out += line + QLatin1Char('\n');
    }
    for (const SetSummary &s : summaries) {
        QString line = QStringLiteral("%1 ").arg(Text::tr("mean (%1 recordings)").arg(s.all.recordings), -keyWidth);
        if (several)
            line += QStringLiteral("%1 ").arg(s.predictionSet.left(16), -16);
        line += QStringLiteral("%1").arg(s.all.frames, 7);
        for (Metric k : kRecordingMetrics)
            line += QStringLiteral(" %1").arg(cell(metricValue(s.all.mean, k)), 9);
        out += line + QLatin1Char('\n');
    }
    const std::vector<LabelSummary> labels = summariseByLabel(result.recordings);
    if (!labels.empty()) {
        out += QLatin1Char('\n') + header(Text::tr("label (recordings)"));
        for (const LabelSummary &l : labels) {
            QString line = QStringLiteral("%1 ").arg(QStringLiteral("%1 (%2)").arg(l.label).arg(l.recordings), -keyWidth);
            if (several)
                line += QStringLiteral("%1 ").arg(l.predictionSet.left(16), -16);
            line += QStringLiteral("%1").arg(l.frames, 7);
            for (Metric k : kRecordingMetrics)
                line += QStringLiteral(" %1").arg(cell(metricValue(l.mean, k)), 9);
            out += line + QLatin1Char('\n');
        }
    }
    return out;
}

MetricsResult readResultFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw FileError(path, Text::tr("cannot open: %1").arg(f.errorString()));
    const QByteArray data = f.readAll();
    const QByteArray head = data.trimmed().left(1);
    if (head == "{") {
        QJsonParseError err;
        const QJsonDocument doc = QJsonDocument::fromJson(data, &err);
        if (err.error != QJsonParseError::NoError)
            throw FileError(path, Text::tr("invalid JSON at byte %1: %2").arg(err.offset).arg(err.errorString()));
        return fromJson(doc.object(), path);
    }
    return fromCsv(data, path);
}

MetricsResult mergeResults(const std::vector<MetricsResult> &parts, const QStringList &paths)
{
    MetricsResult out;
    if (parts.empty())
        return out;
    out.settings = parts.front().settings;
    QSet<QString> seen;
    auto addUnique = [](QStringList &to, const QStringList &from) {
        for (const QString &s : from)
            if (!to.contains(s))
                to << s;
    };
    for (size_t i = 0; i < parts.size(); ++i) {
        const MetricsResult &p = parts[i];
        if (p.settings != out.settings)
            throw FileError(paths.value(int(i)), Text::tr("was computed with other settings than %1; shards must share every option").arg(paths.value(0)));
        addUnique(out.predictionSets, p.predictionSets);
        out.unpairedPredictions.resize(size_t(out.predictionSets.size()));
        for (const RecordingMetrics &m : p.recordings) {
            const QString id = m.key.text + QLatin1Char('\x1f') + m.predictionSet;
            if (seen.contains(id))
                throw FileError(paths.value(int(i)), Text::tr("recording %1 (%2) is also in another input; were the same shard's outputs given twice?").arg(m.key.text, m.predictionSet));
            seen.insert(id);
            out.recordings.push_back(m);
        }
        addUnique(out.unpairedGroundTruth, p.unpairedGroundTruth);
        for (int s = 0; s < p.predictionSets.size(); ++s) {
            const int to = int(out.predictionSets.indexOf(p.predictionSets[s]));
            if (size_t(s) < p.unpairedPredictions.size())
                addUnique(out.unpairedPredictions[size_t(to)], p.unpairedPredictions[size_t(s)]);
        }
        addUnique(out.unmatchedNames, p.unmatchedNames);
        addUnique(out.duplicateKeys, p.duplicateKeys);
        out.failures.insert(out.failures.end(), p.failures.begin(), p.failures.end());
    }
    out.sortRecordings();
    return out;
}

}  // namespace aubs::metrics
