// The one table CSV writer and reader (core/io/csv_table.h): RFC 4180 quoting written and read
// back exactly (commas, quotes, line breaks inside fields), numbers that round-trip, the line of
// each row for errors, and clear errors for a quote left open or text after a closing quote.
#include "test_support.h"

#include "core/io/csv_table.h"
#include "core/metrics/metrics_result.h"

#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <limits>

using namespace aubs;

class TestCsvTable : public QObject {
    Q_OBJECT

private slots:
    void fieldsAreQuotedOnlyWhenNeeded()
    {
        QCOMPARE(csvField(QStringLiteral("plain")), QStringLiteral("plain"));
        QCOMPARE(csvField(QStringLiteral("a,b")), QStringLiteral("\"a,b\""));
        QCOMPARE(csvField(QStringLiteral("say \"hi\"")), QStringLiteral("\"say \"\"hi\"\"\""));
        QCOMPARE(csvField(QStringLiteral("two\nlines")), QStringLiteral("\"two\nlines\""));
        QCOMPARE(csvField(QStringLiteral("a\tb"), QLatin1Char('\t')), QStringLiteral("\"a\tb\""));
        QCOMPARE(csvRecord({QStringLiteral("x"), QStringLiteral("y,z")}), QStringLiteral("x,\"y,z\"\n"));
    }

    void numbersRoundTrip()
    {
        for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 123456789.0, 0.0})
            QCOMPARE(csvNumber(v).toDouble(), v);
        QCOMPARE(csvNumber(0.1), QStringLiteral("0.1"));
        QCOMPARE(csvNumber(std::numeric_limits<double>::quiet_NaN()), QString());
        QCOMPARE(csvNumber(std::numeric_limits<double>::infinity()), QStringLiteral("inf"));
        QCOMPARE(csvNumber(-std::numeric_limits<double>::infinity()), QStringLiteral("-inf"));
    }

    void quotedFieldsRoundTrip()
    {
        const std::vector<QStringList> rows{{QStringLiteral("a,b"), QStringLiteral("line one\nline two"), QStringLiteral("\"q\"")},
                                            {QString(), QStringLiteral("  kept  "), QStringLiteral("\r\n")},
                                            {QStringLiteral("日本語"), QStringLiteral("x"), QStringLiteral("y")}};
        QString text = csvRecord({QStringLiteral("first"), QStringLiteral("second"), QStringLiteral("third")});
        for (const QStringList &r : rows)
            text += csvRecord(r);
        const CsvTable t = parseCsvTable(text.toUtf8(), QStringLiteral("t.csv"));
        QCOMPARE(t.header, (QStringList{QStringLiteral("first"), QStringLiteral("second"), QStringLiteral("third")}));
        QCOMPARE(int(t.rows.size()), 3);
        for (size_t r = 0; r < rows.size(); ++r)
            QCOMPARE(t.rows[r], rows[r]);
        // Lines: the header is line 1, the first row spans lines 2-3, the second 4-5.
        QCOMPARE(t.lines, (std::vector<qint64>{2, 4, 6}));
        QCOMPARE(t.column(QStringLiteral("third")), 2);
        QCOMPARE(t.column(QStringLiteral("absent")), -1);
    }

    void blankLinesAndCrlf()
    {
        const CsvTable t = parseCsvTable("\xEF\xBB\xBF" "a,b\r\n\r\n1,\"x\r\ny\"\r\n 2 , z\r\n", QStringLiteral("t.csv"));
        QCOMPARE(t.header, (QStringList{QStringLiteral("a"), QStringLiteral("b")}));
        QCOMPARE(int(t.rows.size()), 2);
        QCOMPARE(t.rows[0][1], QStringLiteral("x\r\ny"));
        QCOMPARE(t.rows[1], (QStringList{QStringLiteral("2"), QStringLiteral("z")}));  // unquoted: trimmed
        QCOMPARE(t.lines, (std::vector<qint64>{3, 5}));
    }

    void errorsNameLineAndColumn()
    {
        try {
            parseCsvTable("a,b\n1,\"open\n2,3\n", QStringLiteral("open.csv"));
            QFAIL("no error");
        } catch (const FileError &e) {
            QCOMPARE(e.path(), QStringLiteral("open.csv"));
            QCOMPARE(e.line(), 2);
            QCOMPARE(e.column(), 2);
            QVERIFY(e.message().contains(QStringLiteral("never closed")));
        }
        try {
            parseCsvTable("a,b\n\"x\"y,2\n", QStringLiteral("after.csv"));
            QFAIL("no error");
        } catch (const FileError &e) {
            QCOMPARE(e.line(), 2);
            QCOMPARE(e.column(), 1);
        }
        QVERIFY_THROWS_EXCEPTION(FileError, parseCsvTable("\n\n", QStringLiteral("empty.csv")));
    }

    // The metrics result CSV (`aubs metrics --out`) now reads back a field holding a newline,
    // which its old line-splitting reader did not.
    void metricsResultWithNewlineInAPath()
    {
        metrics::MetricsResult r;
        r.predictionSets = {QStringLiteral("GRU, v2")};
        metrics::RecordingMetrics m;
        m.key = {QStringLiteral("P1!high!S1"), QStringLiteral("P1"), QStringLiteral("high"), QStringLiteral("S1")};
        m.predictionSet = QStringLiteral("GRU, v2");
        m.frames = 10;
        m.overall.rmse = 0.125;
        m.overall.r2 = std::numeric_limits<double>::quiet_NaN();
        m.groundTruthPath = QStringLiteral("/data/odd\nname \"1\".csv");
        m.predictionPath = QStringLiteral("/data/_pred_1.csv");
        r.recordings.push_back(m);
        const metrics::MetricsResult back = metrics::fromCsv(metrics::toCsv(r).toUtf8(), QStringLiteral("r.csv"));
        QCOMPARE(int(back.recordings.size()), 1);
        QCOMPARE(back.recordings[0].groundTruthPath, m.groundTruthPath);
        QCOMPARE(back.recordings[0].predictionSet, m.predictionSet);
        QCOMPARE(back.recordings[0].overall.rmse, 0.125);
        QVERIFY(std::isnan(back.recordings[0].overall.r2));
    }
};

QTEST_MAIN(TestCsvTable)
#include "test_csv_table.moc"
