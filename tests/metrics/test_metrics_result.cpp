// Writing and reading results (JSON, CSV) and merging shard outputs into one run's result.

#include "core/io/file_error.h"
#include "core/metrics/metrics_result.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTest>
#include <cmath>

using namespace aubs;
using namespace aubs::metrics;

namespace {

MetricsResult sample(int n)
{
    MetricsResult r;
    r.predictionSets = {QStringLiteral("GRU")};
    r.unpairedPredictions.resize(1);
    r.settings = settingsJson({}, {});
    for (int i = 0; i < n; ++i) {
        RecordingMetrics m;
        m.key = {QStringLiteral("p%1!high!s%2").arg(i % 3).arg(i), QStringLiteral("p%1").arg(i % 3),
                 QStringLiteral("high"), QStringLiteral("s%1").arg(i)};
        m.predictionSet = QStringLiteral("GRU");
        m.frames = 300 + i;
        m.groundTruthFrames = m.predictionFrames = m.frames;
        m.overall = {0.03 + i * 1e-3 / 3.0, 0.01, 0.7 - i * 0.01, 0.9, std::nan(""), 0.8, 0.75, m.frames * 52};
        if (i == 1)
            m.overall.r2 = std::nan("");
        m.groundTruthPath = QStringLiteral("/data/gt, with comma/%1.csv").arg(m.key.text);
        m.predictionPath = QStringLiteral("/data/pred/_pred_%1.csv").arg(m.key.text);
        m.channels.push_back({QStringLiteral("jawOpen"), m.overall});
        r.recordings.push_back(m);
    }
    return r;
}

void compareRows(const MetricsResult &a, const MetricsResult &b)
{
    QCOMPARE(a.recordings.size(), b.recordings.size());
    for (size_t i = 0; i < a.recordings.size(); ++i) {
        const auto &x = a.recordings[i], &y = b.recordings[i];
        QCOMPARE(x.key.text, y.key.text);
        QCOMPARE(x.key.participant, y.key.participant);
        QCOMPARE(x.frames, y.frames);
        QCOMPARE(x.groundTruthPath, y.groundTruthPath);
        for (Metric m : kRecordingMetrics) {
            const double u = metricValue(x.overall, m), v = metricValue(y.overall, m);
            QVERIFY2((std::isnan(u) && std::isnan(v)) || u == v, qPrintable(metricId(m)));
        }
    }
}

}  // namespace

class TestMetricsResult : public QObject {
    Q_OBJECT
private slots:
    void jsonRoundTripIsExact()
    {
        const MetricsResult r = sample(5);
        const QJsonObject json = toJson(r, summariseBySet(r.recordings, {}), true);
        QVERIFY(json.value("mean").toObject().contains("rmse"));
        QVERIFY(json.value("recordings").toArray()[1].toObject().value("r2").isNull());
        const QByteArray text = QJsonDocument(json).toJson();
        const MetricsResult back = fromJson(QJsonDocument::fromJson(text).object(), "x.json");
        compareRows(r, back);
        QCOMPARE(back.recordings[0].channels.size(), size_t(1));
        QCOMPARE(back.settings, r.settings);
    }

    void csvRoundTripIsExact()
    {
        const MetricsResult r = sample(4);
        const MetricsResult back = fromCsv(toCsv(r).toUtf8(), "x.csv");
        compareRows(r, back);
    }

    void badCsvNamesLineAndColumn()
    {
        QByteArray text = toCsv(sample(2)).toUtf8();
        // Numbers are written shortest-exact (core/io/csv_table.h's csvNumber): precision 0.8 is "0.8".
        text.replace(",0.8,", ",zero point eight,");
        QVERIFY(text.contains("zero point eight"));
        try {
            fromCsv(text, "bad.csv");
            QFAIL("no error");
        } catch (const FileError &e) {
            QCOMPARE(e.line(), 2);
            QVERIFY(e.message().contains("precision"));
        }
    }

    void shardsMergeIntoOneRun()
    {
        MetricsResult whole = sample(7);
        whole.sortRecordings();  // one run's order: by key
        MetricsResult a = whole, b = whole;
        a.recordings.clear();
        b.recordings.clear();
        for (size_t i = 0; i < whole.recordings.size(); ++i)
            (i % 2 ? b : a).recordings.push_back(whole.recordings[i]);
        // Shard outputs go through files: merge reads what the shards wrote.
        const MetricsResult ja = fromJson(toJson(a, {}, false), "a.json");
        const MetricsResult cb = fromCsv(toCsv(b).toUtf8(), "b.csv");
        MetricsResult cbWithSettings = cb;
        cbWithSettings.settings = ja.settings;
        const MetricsResult merged = mergeResults({cbWithSettings, ja}, {"b.csv", "a.json"});
        compareRows(whole, merged);
        const BootstrapOptions boot{500, 42, 0.95};
        const Summary s1 = summariseBySet(whole.recordings, boot)[0].all;
        const Summary s2 = summariseBySet(merged.recordings, boot)[0].all;
        QCOMPARE(s1.mean.rmse, s2.mean.rmse);
        QCOMPARE(s1.ciLow.rmse, s2.ciLow.rmse);
    }

    void mergeRefusesMismatchesAndDuplicates()
    {
        MetricsResult a = sample(2), b = sample(2);
        QVERIFY_THROWS_EXCEPTION(FileError, mergeResults({a, b}, {"a", "b"}));  // same rows twice
        b.recordings.clear();
        b.settings.insert("mode", "time");
        QVERIFY_THROWS_EXCEPTION(FileError, mergeResults({a, b}, {"a", "b"}));
    }

    void notAResult()
    {
        QVERIFY_THROWS_EXCEPTION(FileError, fromJson(QJsonObject{{"tool", "other"}}, "o.json"));
        QVERIFY_THROWS_EXCEPTION(FileError, fromCsv("a,b\n1,2\n", "o.csv"));
    }
};

QTEST_GUILESS_MAIN(TestMetricsResult)
#include "test_metrics_result.moc"
