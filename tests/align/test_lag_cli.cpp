// `aubs lag` end to end on the committed file pairs (tests/data/align/pairs, paper naming): the
// numbers SciPy computed for the same files, the batch table's layout, pairing, outliers,
// sharding, the corrected-pair export, and bad input.

#include "cli_support.h"
#include "lag_fixtures.h"

#include "core/io/format.h"

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>

using namespace aubs;

namespace {

test::CliRun aubsLag(const QStringList &args)
{
    return test::runAubs(QStringList{QStringLiteral("lag")} + args);
}

QString pairsDir(const QString &side)
{
    return test::dataPath(QStringLiteral("align/pairs/") + side);
}

QList<QStringList> readCsv(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QList<QStringList> rows;
    for (const QByteArray &line : f.readAll().split('\n'))
        if (!line.isEmpty())
            rows << QString::fromUtf8(line).split(QLatin1Char(','));
    return rows;
}

}  // namespace

class TestLagCli : public QObject {
    Q_OBJECT
private slots:
    void singlePairJsonMatchesScipy_data();
    void singlePairJsonMatchesScipy();
    void singlePairTextNamesTheFigures();
    void timedMethodFindsTheKnownOffset();
    void batchTableHasThePapersLayout();
    void shardsSplitTheTable();
    void exportWritesThePapersCorrectedPairs();
    void badInputIsReported();
};

void TestLagCli::singlePairJsonMatchesScipy_data()
{
    QTest::addColumn<QJsonObject>("pair");
    for (const QJsonValue &p : test::loadFixture(QStringLiteral("pairs_expected.json"))[QStringLiteral("pairs")].toArray())
        QTest::newRow(qPrintable(p[QStringLiteral("key")].toString())) << p.toObject();
}

void TestLagCli::singlePairJsonMatchesScipy()
{
    QFETCH(QJsonObject, pair);
    const QString of = test::dataPath(QStringLiteral("align/") + pair[QStringLiteral("openface")].toString());
    const QString ar = test::dataPath(QStringLiteral("align/") + pair[QStringLiteral("arkit")].toString());
    const test::CliRun r = aubsLag({QStringLiteral("--openface"), of, QStringLiteral("--arkit"), ar, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(j[QStringLiteral("max_lag")].toInt(), pair[QStringLiteral("max_lag")].toInt());
    QVERIFY(test::relativelyEqual(j[QStringLiteral("max_corr")].toDouble(), pair[QStringLiteral("max_corr")].toDouble(), 1e-9));
    QCOMPARE(j[QStringLiteral("n_frames_openface")].toInt(), pair[QStringLiteral("n_frames_openface")].toInt());
    QCOMPARE(j[QStringLiteral("n_frames_arkit")].toInt(), pair[QStringLiteral("n_frames_arkit")].toInt());
    QCOMPARE(j[QStringLiteral("outlier")].toBool(), pair[QStringLiteral("outlier")].toBool());
    const Track arkit = readTrack(ar);
    QVERIFY(std::abs(j[QStringLiteral("delay_s")].toDouble() - std::abs(j[QStringLiteral("max_lag")].toInt()) / arkit.measuredRate()) < 1e-12);
    QCOMPARE(j[QStringLiteral("method")].toString(), QStringLiteral("paper"));
}

void TestLagCli::singlePairTextNamesTheFigures()
{
    const QJsonObject pair = test::loadFixture(QStringLiteral("pairs_expected.json"))[QStringLiteral("pairs")].toArray().first().toObject();
    const test::CliRun r = aubsLag({QStringLiteral("--openface"), test::dataPath(QStringLiteral("align/") + pair[QStringLiteral("openface")].toString()),
                           QStringLiteral("--arkit"), test::dataPath(QStringLiteral("align/") + pair[QStringLiteral("arkit")].toString())});
    QCOMPARE(r.exitCode, 0);
    for (const char *word : {"max_lag", "delay_s", "max_corr", "offset_s", "fps"})
        QVERIFY2(r.out.contains(word), r.out.constData());
    QVERIFY(r.out.contains(QByteArray::number(pair[QStringLiteral("max_lag")].toInt())));
}

void TestLagCli::timedMethodFindsTheKnownOffset()
{
    for (const QJsonValue &p : test::loadFixture(QStringLiteral("pairs_expected.json"))[QStringLiteral("pairs")].toArray()) {
        const QString of = test::dataPath(QStringLiteral("align/") + p[QStringLiteral("openface")].toString());
        const QString ar = test::dataPath(QStringLiteral("align/") + p[QStringLiteral("arkit")].toString());
        const test::CliRun r = aubsLag({QStringLiteral("--openface"), of, QStringLiteral("--arkit"), ar, QStringLiteral("--json"),
                               QStringLiteral("--method"), QStringLiteral("ncc-time"), QStringLiteral("--max-lag-s"), QStringLiteral("2")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject j = QJsonDocument::fromJson(r.out).object();
        // The files' own clocks differ (timecodes); the offset includes that difference.
        const double startDifference = readTrack(of).startTime() - readTrack(ar).startTime();
        const double known = p[QStringLiteral("known_offset_s")].toDouble() + startDifference;
        QVERIFY2(std::abs(j[QStringLiteral("offset_s")].toDouble() - known) < 0.5 / 60,
                 qPrintable(QStringLiteral("%1: offset %2, known %3").arg(p[QStringLiteral("key")].toString())
                                .arg(j[QStringLiteral("offset_s")].toDouble()).arg(known)));
        QVERIFY(j[QStringLiteral("peak_ncc")].toDouble() > 0.8);
    }
}

void TestLagCli::batchTableHasThePapersLayout()
{
    QTemporaryDir tmp;
    const QString out = tmp.filePath(QStringLiteral("lag.csv"));
    const test::CliRun r = aubsLag({QStringLiteral("--openface-dir"), pairsDir(QStringLiteral("openface")), QStringLiteral("--arkit-dir"),
                           pairsDir(QStringLiteral("arkit")), QStringLiteral("--out"), out, QStringLiteral("--jobs"), QStringLiteral("2")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("unpaired OpenFace file") && r.err.contains("EMOTION100_099"), r.err.constData());
    const QList<QStringList> rows = readCsv(out);
    QCOMPARE(rows.value(0), (QStringList{QStringLiteral("participant_id"), QStringLiteral("blendshape_scriptID"),
                                         QStringLiteral("average_frame_rate_OF"), QStringLiteral("average_frame_rate_ARKIT"),
                                         QStringLiteral("n_frames_OF"), QStringLiteral("n_frame_ARKIT"), QStringLiteral("max_lag"),
                                         QStringLiteral("delay_ms"), QStringLiteral("max_corr"), QStringLiteral("outlier")}));
    const QJsonArray expected = test::loadFixture(QStringLiteral("pairs_expected.json"))[QStringLiteral("pairs")].toArray();
    QCOMPARE(rows.size(), expected.size() + 1);
    for (const QJsonValue &p : expected) {
        const QString key = p[QStringLiteral("key")].toString();
        const QString participant = key.section(QLatin1Char('!'), 0, 0);
        const QString arkitName = QFileInfo(p[QStringLiteral("arkit")].toString()).fileName();
        const QString scriptId = arkitName.left(arkitName.lastIndexOf(QLatin1Char('_')));
        const auto row = std::find_if(rows.begin(), rows.end(), [&](const QStringList &r) { return r.value(1) == scriptId; });
        QVERIFY2(row != rows.end(), qPrintable(scriptId));
        QCOMPARE(row->value(0), participant);
        QCOMPARE(row->value(4).toInt(), p[QStringLiteral("n_frames_openface")].toInt());
        QCOMPARE(row->value(5).toInt(), p[QStringLiteral("n_frames_arkit")].toInt());
        QCOMPARE(row->value(6).toInt(), p[QStringLiteral("max_lag")].toInt());
        QVERIFY(test::relativelyEqual(row->value(8).toDouble(), p[QStringLiteral("max_corr")].toDouble(), 1e-9));
        QCOMPARE(row->value(9), p[QStringLiteral("outlier")].toBool() ? QStringLiteral("1") : QStringLiteral("0"));
        QVERIFY(std::abs(row->value(2).toDouble() - 58.0) < 0.5);  // OpenFace rate from timestamps
    }
}

void TestLagCli::shardsSplitTheTable()
{
    QTemporaryDir tmp;
    QSet<QString> seen;
    int total = 0;
    for (int k = 1; k <= 2; ++k) {
        const QString out = tmp.filePath(QStringLiteral("lag%1.csv").arg(k));
        const test::CliRun r = aubsLag({QStringLiteral("--openface-dir"), pairsDir(QStringLiteral("openface")), QStringLiteral("--arkit-dir"),
                               pairsDir(QStringLiteral("arkit")), QStringLiteral("--out"), out, QStringLiteral("--shard"),
                               QStringLiteral("%1/2").arg(k)});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QList<QStringList> rows = readCsv(out);
        for (qsizetype i = 1; i < rows.size(); ++i) {
            QVERIFY(!seen.contains(rows[i][1]));
            seen.insert(rows[i][1]);
            ++total;
        }
    }
    QCOMPARE(total, int(test::loadFixture(QStringLiteral("pairs_expected.json"))[QStringLiteral("pairs")].toArray().size()));
}

void TestLagCli::exportWritesThePapersCorrectedPairs()
{
    QTemporaryDir tmp;
    const test::CliRun r = aubsLag({QStringLiteral("--openface-dir"), pairsDir(QStringLiteral("openface")), QStringLiteral("--arkit-dir"),
                           pairsDir(QStringLiteral("arkit")), QStringLiteral("--out"), tmp.filePath(QStringLiteral("lag.csv")),
                           QStringLiteral("--export-aligned"), tmp.filePath(QStringLiteral("aligned"))});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    for (const QJsonValue &p : test::loadFixture(QStringLiteral("pairs_expected.json"))[QStringLiteral("pairs")].toArray()) {
        const QString key = p[QStringLiteral("key")].toString();
        const QString gt = tmp.filePath(QStringLiteral("aligned/ground_truth/") + key + QStringLiteral(".csv"));
        const QString au = tmp.filePath(QStringLiteral("aligned/au/") + key + QStringLiteral(".csv"));
        if (p[QStringLiteral("outlier")].toBool()) {
            QVERIFY(!QFileInfo::exists(gt));  // the paper leaves outliers out of the data set
            continue;
        }
        const QList<QStringList> g = readCsv(gt), a = readCsv(au);
        QCOMPARE(g.value(0).size(), 52);
        QCOMPARE(g.value(0).value(0), QStringLiteral("EyeBlinkLeft"));
        QCOMPARE(g.value(0).value(17), QStringLiteral("JawOpen"));
        QCOMPARE(a.value(0).size(), 17);
        QCOMPARE(a.value(0).value(15), QStringLiteral("AU26_r"));
        // drop |max_lag| ARKit rows, cut to the shorter
        const int rows = std::min(p[QStringLiteral("n_frames_openface")].toInt(),
                                  p[QStringLiteral("n_frames_arkit")].toInt() - std::abs(p[QStringLiteral("max_lag")].toInt()));
        QCOMPARE(g.size() - 1, rows);
        QCOMPARE(a.size() - 1, rows);
        // The ground truth reads back as a plain blend-shape file, 60 fps nominal.
        QCOMPARE(readTrack(gt).sampleCount(), rows);
    }
}

void TestLagCli::badInputIsReported()
{
    test::CliRun r = aubsLag({QStringLiteral("--openface"), QStringLiteral("/nonexistent.csv"), QStringLiteral("--arkit"), QStringLiteral("/nonexistent2.csv")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("nonexistent.csv"));
    r = aubsLag({QStringLiteral("--method"), QStringLiteral("best")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("paper, ncc, ncc-time"));
    r = aubsLag({QStringLiteral("--openface-dir"), pairsDir(QStringLiteral("openface"))});
    QCOMPARE(r.exitCode, 2);
    r = aubsLag({QStringLiteral("--openface-dir"), pairsDir(QStringLiteral("openface")), QStringLiteral("--arkit-dir"),
                 pairsDir(QStringLiteral("arkit")), QStringLiteral("--out"), QStringLiteral("/tmp/x.csv"),
                 QStringLiteral("--key-pattern"), QStringLiteral("(")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("--key-pattern"));
    // The OpenFace file as the ARKit side: no jawOpen channel, named with the file.
    const QString of = test::dataPath(QStringLiteral("align/pairs/openface/p02!normal!vowel_0!10-00-00-00.csv"));
    r = aubsLag({QStringLiteral("--openface"), of, QStringLiteral("--arkit"), of});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("jawOpen") && r.err.contains("vowel_0"), r.err.constData());
}

QTEST_GUILESS_MAIN(TestLagCli)
#include "test_lag_cli.moc"
