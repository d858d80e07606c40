// `--shard slurm` and `--jobs` inside a Slurm job (studio/cli/slurm_environment.h), through the
// real aubs binary with Slurm's variables set as sbatch sets them: the shard read from the array
// task equals the explicit --shard K/N, and a variable that is missing, not a number or out of
// range is refused with its name (exit 2). The daemons themselves are test_slurm's.

#include "cli_support.h"
#include "metrics_pairs.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using aubs::test::CliRun;
using aubs::test::runAubs;

class TestSlurmShard : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;

    QStringList metrics(const QString &shard) const
    {
        return {QStringLiteral("metrics"), QStringLiteral("--gt"), m_dir.filePath(QStringLiteral("gt")),
                QStringLiteral("--pred"), QStringLiteral("GRU=") + m_dir.filePath(QStringLiteral("pred")),
                QStringLiteral("--shard"), shard, QStringLiteral("--json")};
    }

    static QProcessEnvironment slurm(std::initializer_list<std::pair<const char *, const char *>> vars)
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char *v : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_COUNT",
                              "SLURM_ARRAY_TASK_STEP", "SLURM_CPUS_PER_TASK"})
            env.remove(QString::fromLatin1(v));
        for (const auto &[k, v] : vars)
            env.insert(QString::fromLatin1(k), QString::fromLatin1(v));
        return env;
    }

    static QStringList keys(const CliRun &r)
    {
        QStringList out;
        for (const QJsonValue &v : QJsonDocument::fromJson(r.out).object().value(QStringLiteral("recordings")).toArray())
            out << v.toObject().value(QStringLiteral("key")).toString();
        return out;
    }

private slots:
    void initTestCase() { aubs::test::writeMetricsPairs(m_dir.path(), 10); }

    void arrayTaskIsTheShard_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("first");
        QTest::addColumn<QString>("explicitShard");
        QTest::newRow("--array=0-3, task 0") << "0" << "0" << "1/4";
        QTest::newRow("--array=0-3, task 3") << "3" << "0" << "4/4";
        QTest::newRow("--array=1-4, task 2") << "2" << "1" << "2/4";
    }

    void arrayTaskIsTheShard()
    {
        QFETCH(QString, id);
        QFETCH(QString, first);
        QFETCH(QString, explicitShard);
        const CliRun fromSlurm = runAubs(metrics(QStringLiteral("slurm")), 120000,
                                         slurm({{"SLURM_ARRAY_TASK_ID", qPrintable(id)},
                                                {"SLURM_ARRAY_TASK_MIN", qPrintable(first)},
                                                {"SLURM_ARRAY_TASK_COUNT", "4"}}));
        QVERIFY2(fromSlurm.exitCode == 0, fromSlurm.err.constData());
        const CliRun given = runAubs(metrics(explicitShard), 120000, slurm({}));
        QCOMPARE(given.exitCode, 0);
        QVERIFY(!keys(given).isEmpty());
        QCOMPARE(keys(fromSlurm), keys(given));
    }

    void rerunOfOneShardKnowsTheCount()
    {
        // sbatch --array=2 --export=ALL,AUBS_SHARDS=4: Slurm says COUNT=1, slurm/4 says shard 3 of 4.
        const CliRun rerun = runAubs(metrics(QStringLiteral("slurm/4")), 120000,
                                     slurm({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "2"},
                                            {"SLURM_ARRAY_TASK_COUNT", "1"}}));
        QVERIFY2(rerun.exitCode == 0, rerun.err.constData());
        QCOMPARE(keys(rerun), keys(runAubs(metrics(QStringLiteral("3/4")), 120000, slurm({}))));
    }

    void badVariablesAreRefusedByName_data()
    {
        QTest::addColumn<QString>("shard");
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("count");
        QTest::addColumn<QString>("step");
        QTest::addColumn<QString>("named");
        QTest::newRow("outside a job") << "slurm" << "" << "" << "" << "SLURM_ARRAY_TASK_ID is not set";
        QTest::newRow("not a number") << "slurm" << "abc" << "4" << "" << "SLURM_ARRAY_TASK_ID must be a whole number";
        QTest::newRow("count not a number") << "slurm" << "1" << "4x" << "" << "SLURM_ARRAY_TASK_COUNT must be";
        QTest::newRow("a stepped array") << "slurm" << "2" << "2" << "2" << "SLURM_ARRAY_TASK_STEP";
        QTest::newRow("id past the count") << "slurm/4" << "4" << "1" << "" << "not a shard number 0..3";
        QTest::newRow("slurm/0") << "slurm/0" << "0" << "1" << "" << "expected slurm/N";
    }

    void badVariablesAreRefusedByName()
    {
        QFETCH(QString, shard);
        QFETCH(QString, id);
        QFETCH(QString, count);
        QFETCH(QString, step);
        QFETCH(QString, named);
        QProcessEnvironment env = slurm({{"SLURM_ARRAY_TASK_MIN", "0"}});
        if (!id.isEmpty())
            env.insert(QStringLiteral("SLURM_ARRAY_TASK_ID"), id);
        if (!count.isEmpty())
            env.insert(QStringLiteral("SLURM_ARRAY_TASK_COUNT"), count);
        if (!step.isEmpty())
            env.insert(QStringLiteral("SLURM_ARRAY_TASK_STEP"), step);
        const CliRun r = runAubs(metrics(shard), 120000, env);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(named.toUtf8()), r.err.constData());
    }

    void jobsFollowCpusPerTask()
    {
        const CliRun bad = runAubs(metrics(QStringLiteral("1/1")), 120000, slurm({{"SLURM_CPUS_PER_TASK", "two"}}));
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains("SLURM_CPUS_PER_TASK must be a whole number"), bad.err.constData());
        const CliRun one = runAubs(metrics(QStringLiteral("1/1")), 120000, slurm({{"SLURM_CPUS_PER_TASK", "1"}}));
        QVERIFY2(one.exitCode == 0, one.err.constData());
        QCOMPARE(keys(one).size(), 10);
    }
};

QTEST_GUILESS_MAIN(TestSlurmShard)
#include "test_slurm_shard.moc"
