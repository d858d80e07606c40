// `aubs metrics` and `aubs merge` end to end on generated files with known answers: the paper's
// CSV naming, an EmoTalk-like .npy set (alphabetical names, 30 fps) beside it, JSON and CSV
// outputs, shards merged back, and a bad file reported by name.

#include "cli_support.h"
#include "core/model/vocabulary.h"
#include "npy_fixture.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using aubs::test::CliRun;
using aubs::test::runAubs;

namespace {

// Ground-truth value of shape c at time t: linear in t, so interpolation is exact, and a
// multiple of 1/64 at 60 fps frames so float32 holds it exactly.
double value(int c, int frame60)
{
    return (c % 8) / 64.0 + frame60 / 1024.0;
}

void writeCsv(const QString &path, int frames, double add)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QStringList header;
    for (const QString &n : aubs::vocab::arkitLiveLinkOrder())
        header << aubs::vocab::liveLinkName(n);
    f.write(header.join(',').toUtf8() + "\r\n");
    for (int i = 0; i < frames; ++i) {
        QStringList row;
        for (int c = 0; c < 52; ++c)
            row << QString::number(value(c, i) + add, 'g', 10);
        f.write(row.join(',').toUtf8() + "\r\n");
    }
}

// EmoTalk: N x 52 float32, alphabetical order, 30 fps (every second 60 fps frame).
void writeNpy(const QString &path, int frames60)
{
    const QStringList alpha = aubs::vocab::arkitAlphabeticalOrder();
    const QStringList live = aubs::vocab::arkitLiveLinkOrder();
    const int n = frames60 / 2;
    QByteArray data;
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < 52; ++c) {
            const float v = float(value(int(live.indexOf(alpha[c])), 2 * i));
            data.append(reinterpret_cast<const char *>(&v), 4);
        }
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(aubs::test::npyBytes("<f4", false, QStringLiteral("(%1, 52)").arg(n).toLatin1(), data));
}

}  // namespace

class TestMetricsCli : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    QString gt() const { return m_dir.filePath("gt"); }
    QString gru() const { return m_dir.filePath("gru"); }
    QString emo() const { return m_dir.filePath("emo"); }

private slots:
    void initTestCase()
    {
        for (const char *d : {"gt", "gru", "emo"})
            QDir(m_dir.path()).mkdir(d);
        const char *keys[] = {"P1!high!EMOTION100_001", "P1!low!vowel_4", "P2!normal!vowel_0"};
        for (int k = 0; k < 3; ++k) {
            writeCsv(gt() + "/" + keys[k] + ".csv", 120 + 20 * k, 0);
            writeCsv(gru() + "/_pred_" + keys[k] + ".csv", 120 + 20 * k, 1 / 64.0);
            writeNpy(emo() + "/" + keys[k] + ".npy", 120 + 20 * k);
        }
        writeCsv(gru() + "/_pred_P9!high!vowel_2.csv", 10, 0);  // no ground truth
    }

    void paperModeJson()
    {
        const CliRun r = runAubs({"metrics", "--gt", gt(), "--pred", "GRU=" + gru(), "--json", "--jobs", "2"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.contains("P9!high!vowel_2"));  // the unpaired prediction is reported
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        const QJsonArray recs = o.value("recordings").toArray();
        QCOMPARE(recs.size(), 3);
        const double rmse = std::sqrt(1.0 / 4096 + 1e-7);
        for (const QJsonValue &v : recs) {
            const QJsonObject rec = v.toObject();
            for (const char *k : {"key", "frames", "rmse", "r2", "mae", "cosine", "precision", "recall"})
                QVERIFY2(rec.contains(k), k);
            QVERIFY(std::abs(rec.value("rmse").toDouble() - rmse) < 1e-12);
            QVERIFY(std::abs(rec.value("mae").toDouble() - 1 / 64.0) < 1e-12);
            // Prediction is never zero; ground truth is zero only at frame 0 of shapes c % 8 == 0.
            QCOMPARE(rec.value("recall").toDouble(), 1.0);
        }
        QCOMPARE(recs[0].toObject().value("frames").toInt(), 120);
        QCOMPARE(recs[2].toObject().value("participant").toString(), QStringLiteral("P2"));
        QVERIFY(std::abs(o.value("mean").toObject().value("rmse").toDouble() - rmse) < 1e-12);
    }

    void emoTalkBesideGruInTimeMode()
    {
        const CliRun r = runAubs({"metrics", "--gt", gt(), "--pred", "GRU=" + gru(), "--pred", "EmoTalk=" + emo(),
                            "--mode", "time", "--json", "--per-shape"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value("recordings").toArray().size(), 6);
        const QJsonObject emoMean = o.value("mean").toObject().value("EmoTalk").toObject();
        // Reordered by name and interpolated from 30 to 60 fps, EmoTalk's values equal the ground truth.
        QVERIFY2(emoMean.value("mae").toDouble() < 1e-7, r.out.left(400).constData());
        QVERIFY(emoMean.value("r2").toDouble() > 0.9999999);
        const QJsonObject first = o.value("recordings").toArray()[1].toObject();
        QCOMPARE(first.value("prediction").toString(), QStringLiteral("EmoTalk"));
        QCOMPARE(first.value("shapes").toArray().size(), 52);
        // The 30 fps prediction ends at frame 2*(n-1): the last 60 fps frame lies outside it.
        QCOMPARE(first.value("frames").toInt(), 119);
    }

    void shardsMergeToOneRun()
    {
        const QString a = m_dir.filePath("a.json"), b = m_dir.filePath("b.csv");
        QCOMPARE(runAubs({"metrics", "--gt", gt(), "--pred", "GRU=" + gru(), "--shard", "1/2", "--out", a}).exitCode, 0);
        QCOMPARE(runAubs({"metrics", "--gt", gt(), "--pred", "GRU=" + gru(), "--shard", "2/2", "--out", b}).exitCode, 0);
        const CliRun merged = runAubs({"merge", a, b, "--json"});
        QCOMPARE(merged.exitCode, 0);
        const CliRun whole = runAubs({"metrics", "--gt", gt(), "--pred", "GRU=" + gru(), "--json"});
        const QJsonObject m = QJsonDocument::fromJson(merged.out).object(), w = QJsonDocument::fromJson(whole.out).object();
        QCOMPARE(m.value("mean"), w.value("mean"));
        QCOMPARE(m.value("summary"), w.value("summary"));
        QCOMPARE(m.value("recordings").toArray().size(), 3);
    }

    void badInputNamesTheFile()
    {
        const QString bad = m_dir.filePath("bad");
        QDir().mkpath(bad + "/gt");
        QFile::copy(gt() + "/P1!low!vowel_4.csv", bad + "/gt/P1!low!vowel_4.csv");
        QFile f(bad + "/_pred_P1!low!vowel_4.csv");
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("EyeBlinkLeft,JawOpen\n0.1,zero\n");
        f.close();
        const CliRun r = runAubs({"metrics", "--gt", bad + "/gt", "--pred", bad + "/_pred_P1!low!vowel_4.csv"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("_pred_P1!low!vowel_4.csv:2"), r.err.constData());
        QCOMPARE(runAubs({"metrics", "--gt", gt()}).exitCode, 2);  // no --pred
        QCOMPARE(runAubs({"metrics", "--gt", gt(), "--pred", gru(), "--mode", "index"}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestMetricsCli)
#include "test_metrics_cli.moc"
