// `aubs split` as a user runs it: the JSON equals core/train's split, a folder is keyed as the
// dataset panel keys it, and bad input exits 2 naming the file.

#include "cli_support.h"
#include "core/train/split.h"
#include "test_support.h"
#include "train_test_support.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;

class TestSplitCli : public QObject {
    Q_OBJECT

private slots:
    void printsThePapersSplit()
    {
        QTemporaryDir tmp;
        const QString list = tmp.filePath(QStringLiteral("keys.txt"));
        QStringList keys = test::paperShapedKeys(true);
        std::reverse(keys.begin(), keys.end());
        test::writeFile(list, keys.join(QLatin1Char('\n')).toUtf8() + '\n');
        const test::CliRun r = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), list, QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.value(QLatin1String("train")).toArray().size(), 2625);
        QCOMPARE(o.value(QLatin1String("validation")).toArray().size(), 375);
        QCOMPARE(o.value(QLatin1String("test")).toArray().size(), 750);
        QCOMPARE(train::splitFromJson(r.out, list), train::splitKeys(keys));

        const test::CliRun p = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), list, QStringLiteral("--by"),
                                              QStringLiteral("participant"), QStringLiteral("--seed"), QStringLiteral("7"),
                                              QStringLiteral("--fractions"), QStringLiteral("0.6,0.2,0.2"), QStringLiteral("--json")});
        QVERIFY2(p.exitCode == 0, p.err.constData());
        QCOMPARE(train::splitFromJson(p.out, list), train::splitKeys(keys, {7, {0.6, 0.2, 0.2}, train::SplitBy::Participant}));

        // Text output: part, tab, key.
        const test::CliRun t = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), list});
        QVERIFY2(t.exitCode == 0, t.err.constData());
        const QList<QByteArray> lines = t.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 3750);
        QVERIFY(lines.first().startsWith("train\t"));
        QVERIFY(lines.last().startsWith("test\t"));
        QVERIFY(t.err.contains("2625 train, 375 validation, 750 test"));
    }

    void splitsAFolder()
    {
        QTemporaryDir tmp;
        const QDir dir(tmp.filePath(QStringLiteral("gt")));
        QVERIFY(dir.mkpath(QStringLiteral(".")));
        const QStringList keys = test::paperShapedKeys(false).mid(0, 40);
        for (const QString &k : keys)
            test::writeFile(dir.filePath(k + QStringLiteral(".csv")), "EyeBlinkLeft\n0\n");
        const test::CliRun r = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), dir.path(), QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(train::splitFromJson(r.out, dir.path()), train::splitKeys(keys));
    }

    void badInputExitsTwo()
    {
        QTemporaryDir tmp;
        const QString list = tmp.filePath(QStringLiteral("keys.txt"));
        test::writeFile(list, "a!b!c\nd!e!f\n");
        test::CliRun r = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), list, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 2);  // two keys leave the test part empty
        QVERIFY2(r.err.contains(list.toUtf8()) && r.err.contains("empty"), r.err.constData());
        r = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), list, QStringLiteral("--fractions"), QStringLiteral("0.7,0.2,0.2")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--fractions"), r.err.constData());
        r = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), tmp.filePath(QStringLiteral("absent.txt"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("absent.txt"));
        r = test::runAubs({QStringLiteral("split"), QStringLiteral("--keys"), list, QStringLiteral("--by"), QStringLiteral("speaker")});
        QCOMPARE(r.exitCode, 2);
        r = test::runAubs({QStringLiteral("split")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--keys"));
    }
};

QTEST_GUILESS_MAIN(TestSplitCli)
#include "test_split_cli.moc"
