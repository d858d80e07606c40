// The training data: corrected pairs read as `aubs lag --export-aligned` writes them equal the
// pairs corrected on the way from OpenFace and ARKit folders, bit for bit; the inputs are what
// inference computes from the same OpenFace file; and every bad input of the list is a
// FileError naming the file.

#include "core/align/lag_table.h"
#include "core/infer/prediction.h"
#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/model/vocabulary.h"
#include "core/train/training_data.h"
#include "infer/fixtures.h"
#include "test_support.h"
#include "train_test_support.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;
using namespace aubs::train;

namespace {

QString pairsDir(const char *side)
{
    return test::dataPath(QStringLiteral("align/pairs/") + QLatin1String(side));
}

// A small corrected pair written as the export writes it: frames rows of 17 and 52 values.
void writePair(const QDir &dir, const QString &key, int frames, const QStringList &auHeader = vocab::openFaceIntensityAus(),
               int shapes = 52)
{
    QVERIFY(dir.mkpath(QStringLiteral("au")) && dir.mkpath(QStringLiteral("ground_truth")));
    QByteArray au = auHeader.join(QLatin1Char(',')).toUtf8() + '\n';
    QStringList gtHeader;
    for (const QString &s : vocab::arkitLiveLinkOrder().mid(0, shapes))
        gtHeader << s.at(0).toUpper() + s.mid(1);  // the paper's PascalCase
    QByteArray gt = gtHeader.join(QLatin1Char(',')).toUtf8() + '\n';
    for (int i = 0; i < frames; ++i) {
        QStringList a, g;
        for (qsizetype c = 0; c < auHeader.size(); ++c)
            a << QString::number(0.01 * (i + c));
        for (int c = 0; c < shapes; ++c)
            g << QString::number(0.001 * (i * c % 97));
        au += a.join(QLatin1Char(',')).toUtf8() + '\n';
        gt += g.join(QLatin1Char(',')).toUtf8() + '\n';
    }
    test::writeFile(dir.filePath(QStringLiteral("au/") + key + QStringLiteral(".csv")), au);
    test::writeFile(dir.filePath(QStringLiteral("ground_truth/") + key + QStringLiteral(".csv")), gt);
}

}  // namespace

class TestTrainingData : public QObject {
    Q_OBJECT

private slots:
    void exportedPairsEqualPairsCorrectedOnTheWay()
    {
        const TrainingData direct = readOpenFaceArkit(pairsDir("openface"), pairsDir("arkit"));
        QCOMPARE(direct.keys(), QStringList({"p01!high!EMOTION100_001", "p02!normal!vowel_0"}));
        QVERIFY2(direct.notes.join(QLatin1Char('\n')).contains(QLatin1String("outlier")), qPrintable(direct.notes.join(QLatin1Char('\n'))));
        QCOMPARE(direct.sources.size(), 2);

        // What `aubs lag --export-aligned` writes (the same core call), read back as it is.
        QTemporaryDir tmp;
        const align::Pairing pairing =
            align::pairLagFiles(pairsDir("openface"), pairsDir("arkit"), KeyPattern::paper(), align::paperArkitKeyPattern());
        align::LagBatchOptions batch;
        batch.exportAlignedDir = tmp.path();
        for (const align::LagRow &row : align::computeLagTable(pairing.pairs, batch))
            QVERIFY2(row.error.isEmpty(), qPrintable(row.error));
        const TrainingData exported = readPairsFolder(tmp.path());
        QCOMPARE(exported.keys(), direct.keys());
        for (size_t i = 0; i < direct.pairs.size(); ++i) {
            const TrainingPair &a = direct.pairs[i], &b = exported.pairs[i];
            QCOMPARE(a.input.rows(), 17);
            QCOMPARE(a.target.rows(), 52);
            QVERIFY(a.input.cols() > 200);
            QVERIFY(a.input == b.input);  // bit for bit: nothing applied twice, nothing lost in the text
            QVERIFY(a.target == b.target);
        }
        QCOMPARE(exported.frames(), direct.frames());
        QVERIFY(exported.find(QStringLiteral("p02!normal!vowel_0")));
        QVERIFY(!exported.find(QStringLiteral("p02!low!EMOTION100_017")));
    }

    void inputsAreWhatInferenceComputes()
    {
        const TrainingData data = readOpenFaceArkit(pairsDir("openface"), pairsDir("arkit"));
        infer::ModelInfo info;  // the defaults of a paper checkpoint: x 0.2, 6-frame average
        info.inputChannels = vocab::openFaceIntensityAus();
        for (const TrainingPair &p : data.pairs) {
            const infer::FrameMatrix prepared = infer::prepareInput(info, readTrack(p.inputPath), false);
            QVERIFY(prepared.cols() >= p.input.cols());
            QVERIFY((prepared.leftCols(p.input.cols()) - p.input).cwiseAbs().maxCoeff() <= 1e-7f);
            QVERIFY(p.input.maxCoeff() <= 1.0f);  // intensities 0-5 scaled to 0-1
        }
    }

    void sameDataWithTwoJobsAndProgressCounts()
    {
        QTemporaryDir tmp;
        for (int k = 0; k < 12; ++k)
            writePair(QDir(tmp.path()), QStringLiteral("p%1!high!vowel_%2").arg(k % 3).arg(k), 10 + k);
        const TrainingData one = readPairsFolder(tmp.path());
        qsizetype last = 0, total = 0;
        DataOptions two;
        two.jobs = 2;
        two.progress = [&](qsizetype done, qsizetype n) {
            QVERIFY(done == last + 1);
            last = done;
            total = n;
        };
        const TrainingData other = readPairsFolder(tmp.path(), two);
        QCOMPARE(last, 12);
        QCOMPARE(total, 12);
        QCOMPARE(other.keys(), one.keys());
        for (size_t i = 0; i < one.pairs.size(); ++i)
            QVERIFY(one.pairs[i].input == other.pairs[i].input && one.pairs[i].target == other.pairs[i].target);
        QCOMPARE(one.pairs[0].target(1, 2), 0.002f);  // frame 2, EyeLookDownLeft: 0.001 * (2 * 1)

        const std::atomic_bool cancel{true};
        DataOptions cancelled;
        cancelled.cancel = &cancel;
        QVERIFY_THROWS_EXCEPTION(DataCancelled, readPairsFolder(tmp.path(), cancelled));
    }

    void badPairsAreNamed_data()
    {
        QTest::addColumn<QString>("damage");
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("missing AU") << "missing-au" << "au/b!x!s.csv" << "lacks 1 of the 17 AU intensities: AU45_r";
        QTest::newRow("extra column") << "extra-column" << "au/b!x!s.csv:1:18" << "column AU28_c is not one of the 17";
        QTest::newRow("51 shapes") << "51-shapes" << "ground_truth/b!x!s.csv" << "lacks 1 of the 52 blend shapes: tongueOut";
        QTest::newRow("NaN") << "nan" << "au/b!x!s.csv:4:3" << "AU04_r is nan, not a number";
        QTest::newRow("empty cell") << "empty-cell" << "au/b!x!s.csv:4:3" << "AU04_r is empty, not a number";
        QTest::newRow("frames differ") << "frames-differ" << "ground_truth/b!x!s.csv" << "12 frames, its input";
        QTest::newRow("short") << "short" << "au/b!x!s.csv" << "5 frames, fewer than the 6-frame moving average";
        QTest::newRow("no ground truth") << "no-gt" << "au/b!x!s.csv" << "no ground_truth/b!x!s.csv";
        QTest::newRow("no input") << "no-au" << "ground_truth/b!x!s.csv" << "no au/b!x!s.csv";
    }

    void badPairsAreNamed()
    {
        QFETCH(QString, damage);
        QFETCH(QString, file);
        QFETCH(QString, expected);
        QTemporaryDir tmp;
        const QDir dir(tmp.path());
        writePair(dir, QStringLiteral("a!x!s"), 20);
        const QString key = QStringLiteral("b!x!s");
        if (damage == QLatin1String("missing-au"))
            writePair(dir, key, 20, vocab::openFaceIntensityAus().mid(0, 16));
        else if (damage == QLatin1String("extra-column"))
            writePair(dir, key, 20, vocab::openFaceIntensityAus() + QStringList{QStringLiteral("AU28_c")});
        else if (damage == QLatin1String("51-shapes"))
            writePair(dir, key, 20, vocab::openFaceIntensityAus(), 51);
        else if (damage == QLatin1String("short"))
            writePair(dir, key, 5);
        else
            writePair(dir, key, 20);
        const QString au = dir.filePath(QStringLiteral("au/b!x!s.csv")), gt = dir.filePath(QStringLiteral("ground_truth/b!x!s.csv"));
        auto replaceCell = [&](const char *with) {
            QFile f(au);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QList<QByteArray> lines = f.readAll().split('\n');
            f.close();
            QList<QByteArray> cells = lines[3].split(',');
            cells[2] = with;
            lines[3] = cells.join(',');
            test::writeFile(au, lines.join('\n'));
        };
        if (damage == QLatin1String("nan"))
            replaceCell("nan");
        else if (damage == QLatin1String("empty-cell"))
            replaceCell("");
        else if (damage == QLatin1String("frames-differ")) {
            writePair(QDir(tmp.filePath(QStringLiteral("other"))), key, 12);
            QVERIFY(QFile::remove(gt));
            QVERIFY(QFile::copy(tmp.filePath(QStringLiteral("other/ground_truth/b!x!s.csv")), gt));
        }        else if (damage == QLatin1String("no-gt"))
            QVERIFY(QFile::remove(gt));
        else if (damage == QLatin1String("no-au"))
            QVERIFY(QFile::remove(au));
        const QString e = test::errorOf([&] { readPairsFolder(tmp.path(), {2, {}, nullptr}); });
        QVERIFY2(e.startsWith(dir.filePath(file)) && e.contains(expected), qPrintable(e));
    }

    void badFoldersAndSplitsAreNamed()
    {
        QTemporaryDir tmp;
        QString e = test::errorOf([&] { readPairsFolder(tmp.path()); });
        QVERIFY2(e.startsWith(tmp.path()) && e.contains(QLatin1String("expected au/ and ground_truth/")), qPrintable(e));
        QVERIFY(QDir(tmp.path()).mkpath(QStringLiteral("au")) && QDir(tmp.path()).mkpath(QStringLiteral("ground_truth")));
        QVERIFY(test::errorOf([&] { readPairsFolder(tmp.path()); }).contains(QLatin1String("no corrected pair")));
        QVERIFY(test::errorOf([&] { readOpenFaceArkit(tmp.filePath(QStringLiteral("absent")), pairsDir("arkit")); }).contains(QLatin1String("absent")));

        writePair(QDir(tmp.path()), QStringLiteral("a!x!s"), 8);
        writePair(QDir(tmp.path()), QStringLiteral("b!x!s"), 8);
        writePair(QDir(tmp.path()), QStringLiteral("c!x!s"), 8);
        TrainingData data = readPairsFolder(tmp.path());
        const infer::FrameMatrix b = data.find(QStringLiteral("b!x!s"))->target;
        e = test::errorOf([&] { takeSplit(TrainingData(data), {{"a!x!s", "z!x!s"}, {"b!x!s"}, {"c!x!s", "y!y!y"}}, QStringLiteral("split.json")); });
        QVERIFY2(e.startsWith(QLatin1String("split.json")) && e.contains(QLatin1String("names 2 recordings the data lacks")) &&
                     e.contains(QLatin1String("z!x!s, y!y!y")), qPrintable(e));
        e = test::errorOf([&] { takeSplit(TrainingData(data), {{"c!x!s", "a!x!s"}, {"b!x!s"}, {"c!x!s"}}, QStringLiteral("split.json")); });
        QVERIFY2(e.contains(QLatin1String("key c!x!s is in two parts")), qPrintable(e));
        const SplitData parts = takeSplit(std::move(data), {{"c!x!s"}, {"b!x!s"}, {"a!x!s"}}, QStringLiteral("split.json"));
        QCOMPARE(parts.test.keys, QStringList({"a!x!s"}));
        QCOMPARE(parts.validation.sequences.size(), size_t(1));
        QVERIFY(parts.validation.sequences[0].target == b);
        QCOMPARE(parts.validation.targetPaths, QStringList{QDir(tmp.path()).filePath(QStringLiteral("ground_truth/b!x!s.csv"))});
        QCOMPARE(parts.train.frames(), 8);
    }
};

QTEST_GUILESS_MAIN(TestTrainingData)
#include "test_training_data.moc"
