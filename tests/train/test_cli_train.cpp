// `aubs train` as a user runs it, on teacher data: a random GRUNetPack with larger weights maps
// generated AU sequences to targets; the model `aubs train` makes from them reaches R2 >= 0.9
// against the teacher on the test split, loads as a model (and, with tools/train/
// check_torch_load.py, in PyTorch), and its outputs are whole. A run killed mid-way and resumed
// ends with the same weights as an uninterrupted one; bad input exits 2 naming the file and
// leaves no output behind.

#include "cli_support.h"
#include "core/infer/gru_network.h"
#include "core/infer/model.h"
#include "core/infer/torch_checkpoint.h"
#include "core/train/gru_trainer.h"
#include "test_support.h"
#include "train_test_support.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

using namespace aubs;

namespace {

QStringList trainArgs(const QString &pairs, const QString &out, int epochs)
{
    return {QStringLiteral("train"), QStringLiteral("--pairs"), pairs, QStringLiteral("--out"), out,
            QStringLiteral("--hidden"), QStringLiteral("32"), QStringLiteral("--batch"), QStringLiteral("4"),
            QStringLiteral("--lr"), QStringLiteral("0.003"), QStringLiteral("--epochs"), QString::number(epochs),
            QStringLiteral("--patience"), QStringLiteral("20"), QStringLiteral("--threads"), QStringLiteral("2"),
            QStringLiteral("--jobs"), QStringLiteral("2")};
}


}  // namespace

class TestCliTrain : public QObject {
    Q_OBJECT

    QTemporaryDir m_tmp;
    QString m_pairs;

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        m_pairs = m_tmp.filePath(QStringLiteral("pairs"));
        test::writeTeacherData(QDir(m_pairs));
    }

    void learnsTheTeacher()
    {
        const QString out = m_tmp.filePath(QStringLiteral("model/GRUNetPack_RMSELoss_teacher.pth"));
        QVERIFY(QDir().mkpath(m_tmp.filePath(QStringLiteral("model"))));
        const int epochs = 150;
        const test::CliRun r = test::runAubs(trainArgs(m_pairs, out, epochs), 600000);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        // One progress line per epoch, then the test metrics.
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        int epochLines = 0;
        for (const QByteArray &l : lines)
            epochLines += l.startsWith("epoch ") ? 1 : 0;
        QVERIFY2(epochLines >= 1 && epochLines <= epochs, r.out.constData());
        QVERIFY2(r.err.contains("35 train"), r.err.constData());  // the paper's split of 50: 35 / 5 / 10

        const QJsonObject manifest = aubs::test::readJsonObject(m_tmp.filePath(QStringLiteral("model/GRUNetPack_RMSELoss_teacher.aubsmodel")));
        const QJsonObject training = manifest.value(QLatin1String("training")).toObject();
        const QJsonObject test = training.value(QLatin1String("test_metrics")).toObject();
        qInfo("teacher: %d epochs, kept %d, test R2 %.4f RMSE %.4f precision %.3f recall %.3f, %.1f s", epochLines,
              training.value(QLatin1String("kept_epoch")).toInt(), test.value(QLatin1String("r2")).toDouble(),
              test.value(QLatin1String("rmse")).toDouble(), test.value(QLatin1String("precision")).toDouble(),
              test.value(QLatin1String("recall")).toDouble(), training.value(QLatin1String("seconds")).toDouble());
        QCOMPARE(test.value(QLatin1String("recordings")).toInt(), 10);
        QVERIFY2(test.value(QLatin1String("r2")).toDouble() >= 0.9, r.out.constData());
        QCOMPARE(training.value(QLatin1String("epochs")).toArray().size(), epochLines);
        QCOMPARE(training.value(QLatin1String("split")).toObject().value(QLatin1String("test")).toArray().size(), 10);

        // The model runs as any other: the manifest and the .pth load, and agree.
        const infer::Model model = infer::loadModel(m_tmp.filePath(QStringLiteral("model/GRUNetPack_RMSELoss_teacher.aubsmodel")));
        QCOMPARE(model.network->inputSize(), 17);
        QCOMPARE(model.network->outputSize(), 52);
        QCOMPARE(infer::readTorchCheckpoint(out).keys().size(), 6);
        // The test predictions, in the dataset panel's layout, one per test recording.
        QCOMPARE(QDir(m_tmp.filePath(QStringLiteral("model/GRUNetPack_RMSELoss_teacher.test-predictions")))
                     .entryList({QStringLiteral("_pred_*.csv")}).size(), 10);
        QVERIFY(QFileInfo::exists(m_tmp.filePath(QStringLiteral("model/GRUNetPack_RMSELoss_teacher.test-metrics.json"))));
    }

    void killedAndResumedEqualsUninterrupted()
    {
        const QString whole = m_tmp.filePath(QStringLiteral("whole.pth")), killed = m_tmp.filePath(QStringLiteral("killed.pth"));
        QStringList args = trainArgs(m_pairs, whole, 30);
        args[args.indexOf(QStringLiteral("--patience")) + 1] = QStringLiteral("100");  // a single-valued option is given once
        test::CliRun r = test::runAubs(args, 600000);
        QVERIFY2(r.exitCode == 0, r.err.constData());

        // The same run, killed (SIGKILL) once its second epoch is reported.
        QStringList killedArgs = trainArgs(m_pairs, killed, 30);
        killedArgs[killedArgs.indexOf(QStringLiteral("--patience")) + 1] = QStringLiteral("100");
        QProcess p;
        p.start(QStringLiteral(AUBS_CLI), killedArgs);
        QByteArray seen;
        while (!seen.contains("epoch 2/") && p.state() != QProcess::NotRunning && p.waitForReadyRead(600000))
            seen += p.readAllStandardOutput();
        p.kill();
        p.waitForFinished();
        // Killed 28 epochs before its end: its state is there, nothing in place of the output.
        QVERIFY2(seen.contains("epoch 2/") && !seen.contains("epoch 30/"), seen.constData());
        QVERIFY(!QFileInfo::exists(killed));
        const QString state = m_tmp.filePath(QStringLiteral("killed.training"));
        QVERIFY(QFileInfo::exists(QDir(state).filePath(QStringLiteral("training.state"))));
        r = test::runAubs({QStringLiteral("train"), QStringLiteral("--pairs"), m_pairs, QStringLiteral("--resume"), state,
                           QStringLiteral("--out"), killed, QStringLiteral("--threads"), QStringLiteral("2")}, 600000);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const auto a = infer::readTorchCheckpoint(whole), b = infer::readTorchCheckpoint(killed);
        for (const auto &[key, t] : a.tensors)
            QVERIFY2(b.find(key)->values == t.values, qPrintable(key));  // bit for bit
    }

    void sweepsTableOnesRowsInShards()
    {
        // The bundled sweep, one epoch each, in two shards (as two Slurm array tasks would).
        const QString out = m_tmp.filePath(QStringLiteral("sweep"));
        for (const char *shard : {"1/2", "2/2"}) {
            QStringList args = trainArgs(m_pairs, out, 1);
            args << QStringLiteral("--sweep") << QStringLiteral(AUBS_SOURCE_DIR "/resources/train/table1_sweep.json")
                 << QStringLiteral("--shard") << QLatin1String(shard);
            const test::CliRun r = test::runAubs(args, 600000);
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QVERIFY(r.out.contains(shard[0] == '1' ? "GRUNetPack_none_b8_h256_p10: epoch 1/1" : "GRUNetPack_step_b8_h256_p10: epoch 1/1"));
        }
        const QStringList models = QDir(out).entryList({QStringLiteral("*.aubsmodel")}, QDir::Files, QDir::Name);
        QCOMPARE(models.size(), 5);
        QStringList paths;
        for (const QString &m : models)
            paths << QDir(out).filePath(m);
        const test::CliRun merged = test::runAubs(QStringList{QStringLiteral("merge")} + paths);
        QVERIFY2(merged.exitCode == 0, merged.err.constData());
        const QList<QByteArray> lines = merged.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 6);
        QVERIFY(lines[0].contains("scheduler") && lines[0].contains("activation precision"));
        const QByteArray all = merged.out;
        for (const char *row : {"multistep", "cosine", "step", "none"})
            QVERIFY2(all.contains(row), all.constData());
        for (const QByteArray &line : lines)
            if (line.startsWith("GRUNetPack_none_b4_h128_p30"))
                QCOMPARE(line.simplified().split(' ').mid(1, 5), (QList<QByteArray>{"GRUNetPack", "none", "4", "128", "30"}));
        // A manifest without a training record is named.
        const QString baseline = m_tmp.filePath(QStringLiteral("baseline.aubsmodel"));
        QVERIFY(QFile::copy(QStringLiteral(AUBS_SOURCE_DIR "/resources/models/facs_to_arkit_baseline.json"), baseline));
        const test::CliRun bad = test::runAubs({QStringLiteral("merge"), baseline});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains("baseline.aubsmodel") && bad.err.contains("no \"training\" record"), bad.err.constData());
    }

    void badInputExitsTwoAndWritesNothing()
    {
        const QString out = m_tmp.filePath(QStringLiteral("bad.pth"));
        // A split naming a recording the data lacks.
        const QString split = m_tmp.filePath(QStringLiteral("split.json"));
        test::writeFile(split, R"({"train": ["p0!high!vowel_0", "nobody!high!vowel_9"], "validation": ["p0!high!vowel_1"], "test": ["p0!high!vowel_2"]})");
        test::CliRun r = test::runAubs({QStringLiteral("train"), QStringLiteral("--pairs"), m_pairs, QStringLiteral("--split"), split,
                                        QStringLiteral("--out"), out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(split.toUtf8()) && r.err.contains("nobody!high!vowel_9"), r.err.constData());
        // A key in two parts.
        test::writeFile(split, R"({"train": ["p0!high!vowel_0"], "validation": ["p0!high!vowel_0"], "test": ["p0!high!vowel_2"]})");
        r = test::runAubs({QStringLiteral("train"), QStringLiteral("--pairs"), m_pairs, QStringLiteral("--split"), split, QStringLiteral("--out"), out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("in both"), r.err.constData());
        // An --init checkpoint of another shape (H = 128 for --hidden 32).
        const QString init = test::dataPath(QStringLiteral("infer/gru_h128.pth"));
        r = test::runAubs({QStringLiteral("train"), QStringLiteral("--pairs"), m_pairs, QStringLiteral("--init"), init,
                           QStringLiteral("--hidden"), QStringLiteral("32"), QStringLiteral("--out"), out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("gru_h128.pth") && r.err.contains("hidden size 32"), r.err.constData());
        // The output onto an input.
        r = test::runAubs({QStringLiteral("train"), QStringLiteral("--pairs"), m_pairs, QStringLiteral("--init"), init,
                           QStringLiteral("--hidden"), QStringLiteral("128"), QStringLiteral("--out"), init});
        QCOMPARE(r.exitCode, 2);
        // Usage.
        r = test::runAubs({QStringLiteral("train"), QStringLiteral("--pairs"), m_pairs, QStringLiteral("--out"), out,
                           QStringLiteral("--loss"), QStringLiteral("huber")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--loss"));
        r = test::runAubs({QStringLiteral("train"), QStringLiteral("--out"), out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(!QFileInfo::exists(out));
        QVERIFY(!QFileInfo::exists(m_tmp.filePath(QStringLiteral("bad.aubsmodel"))));
    }
};

QTEST_GUILESS_MAIN(TestCliTrain)
#include "test_cli_train.moc"
