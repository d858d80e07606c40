// scripts/slurm on a real single-node Slurm (slurm_cluster.h): `aubs metrics` as a 4-task array
// job through scripts/slurm/array.sbatch, merged by a dependent job (merge.sbatch), equals one
// unsharded run exactly; a shard rerun alone (AUBS_SHARDS) rejoins it; a missing shard fails the
// merge with its name. docs/slurm.md describes the templates.

#include "cli_support.h"
#include "metrics_pairs.h"
#include "slurm_cluster.h"
#include "test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using aubs::test::runAubs;
using aubs::test::SlurmCluster;

class TestSlurm : public QObject {
    Q_OBJECT
    std::unique_ptr<SlurmCluster> m_cluster;
    QString m_data, m_whole;

    QString script(const char *name) const { return QStringLiteral(AUBS_SOURCE_DIR "/scripts/slurm/") + QLatin1String(name); }

    QProcessEnvironment jobEnvironment(const QString &shards = {}) const
    {
        QProcessEnvironment env;
        env.insert(QStringLiteral("AUBS"), QStringLiteral(AUBS_CLI));
        if (!shards.isEmpty())
            env.insert(QStringLiteral("AUBS_SHARDS"), shards);
        return env;
    }

    // Submits array.sbatch metrics over the data with the given --array, returns the job id.
    QString submitMetrics(const QString &array, const QString &parts, const QString &shards = {})
    {
        QString why;
        const QString id = m_cluster->submit({QStringLiteral("--array=") + array, QStringLiteral("--chdir=") + m_data,
                                              QStringLiteral("--output=") + m_cluster->path(QStringLiteral("log/metrics-%A_%a.log")),
                                              script("array.sbatch"), QStringLiteral("metrics"), parts,
                                              QStringLiteral("--gt"), m_data + QStringLiteral("/gt"), QStringLiteral("--pred"),
                                              QStringLiteral("GRU=") + m_data + QStringLiteral("/pred")},
                                             jobEnvironment(shards), &why);
        if (id.isEmpty())
            qWarning("sbatch failed: %s", qPrintable(why));
        return id;
    }

    QString submitMerge(const QString &after, const QString &parts, const QString &result)
    {
        QString why;
        QStringList args{QStringLiteral("--chdir=") + m_data,
                         QStringLiteral("--output=") + m_cluster->path(QStringLiteral("log/merge-%j.log"))};
        if (!after.isEmpty())
            args << QStringLiteral("--dependency=afterok:") + after;
        args << script("merge.sbatch") << QStringLiteral("metrics") << parts << QStringLiteral("4") << result;
        const QString id = m_cluster->submit(args, jobEnvironment(), &why);
        if (id.isEmpty())
            qWarning("sbatch failed: %s", qPrintable(why));
        return id;
    }

    static void compareResults(const QJsonObject &merged, const QJsonObject &whole)
    {
        QVERIFY(!whole.isEmpty());
        QCOMPARE(merged.value(QStringLiteral("recordings")).toArray().size(), 24);
        for (const char *key : {"prediction_sets", "recordings", "mean", "summary"})
            QCOMPARE(merged.value(QLatin1String(key)), whole.value(QLatin1String(key)));
    }

private slots:
    void initTestCase()
    {
        const QString missing = SlurmCluster::missingProgram();
        if (!missing.isEmpty())
            AUBS_SKIP_UNLESS_CI(QStringLiteral("Slurm is not installed here (no %1; Debian: slurm-wlm, munge)").arg(missing));
        m_cluster = std::make_unique<SlurmCluster>();
        QVERIFY2(m_cluster->ready(), qPrintable(m_cluster->error()));
        m_data = m_cluster->path(QStringLiteral("jobs"));
        QVERIFY(QDir(m_data).mkpath(QStringLiteral("gt")) && QDir(m_data).mkpath(QStringLiteral("pred")));
        aubs::test::writeMetricsPairs(m_data, 24);
        m_whole = m_cluster->path(QStringLiteral("whole.json"));
        const auto whole = runAubs({QStringLiteral("metrics"), QStringLiteral("--gt"), m_data + QStringLiteral("/gt"),
                                    QStringLiteral("--pred"), QStringLiteral("GRU=") + m_data + QStringLiteral("/pred"),
                                    QStringLiteral("--out"), m_whole});
        QVERIFY2(whole.exitCode == 0, whole.err.constData());
    }

    void arrayJobAndDependentMergeEqualOneRun()
    {
        const QString array = submitMetrics(QStringLiteral("0-3"), QStringLiteral("parts"));
        QVERIFY(!array.isEmpty());
        const QString merge = submitMerge(array, QStringLiteral("parts"), QStringLiteral("merged.json"));
        QVERIFY(!merge.isEmpty());
        QCOMPARE(m_cluster->waitFor(merge, 180000), QStringLiteral("COMPLETED"));
        QCOMPARE(m_cluster->waitFor(array, 1000), QStringLiteral("COMPLETED"));
        for (int k = 1; k <= 4; ++k) {
            const QJsonObject part = aubs::test::readJsonObject(m_data + QStringLiteral("/parts/part-%1.json").arg(k));
            QCOMPARE(part.value(QStringLiteral("recordings")).toArray().size(), 6);  // round robin: 24 / 4
        }
        compareResults(aubs::test::readJsonObject(m_data + QStringLiteral("/merged.json")), aubs::test::readJsonObject(m_whole));
    }

    void aFailedShardRerunAloneRejoins()
    {
        // Shard 3 lost (a node died): the merge refuses, naming the file; rerun it alone.
        const QString lost = m_data + QStringLiteral("/parts/part-3.json");
        QVERIFY(QFile::remove(lost));
        const QString refused = submitMerge({}, QStringLiteral("parts"), QStringLiteral("partial.json"));
        QCOMPARE(m_cluster->waitFor(refused, 60000), QStringLiteral("FAILED"));
        QVERIFY(!QFileInfo::exists(m_data + QStringLiteral("/partial.json")));
        QFile log(m_cluster->path(QStringLiteral("log/merge-%1.log").arg(refused)));
        QVERIFY(log.open(QIODevice::ReadOnly));
        const QByteArray text = log.readAll();
        QVERIFY2(text.contains("part-3.json"), text.constData());

        const QString rerun = submitMetrics(QStringLiteral("2"), QStringLiteral("parts"), QStringLiteral("4"));
        const QString merge = submitMerge(rerun, QStringLiteral("parts"), QStringLiteral("rejoined.json"));
        QCOMPARE(m_cluster->waitFor(merge, 120000), QStringLiteral("COMPLETED"));
        compareResults(aubs::test::readJsonObject(m_data + QStringLiteral("/rejoined.json")), aubs::test::readJsonObject(m_whole));
    }

    void cleanupTestCase() { m_cluster.reset(); }  // cancels every job, stops the daemons
};

QTEST_GUILESS_MAIN(TestSlurm)
#include "test_slurm.moc"
