// `aubs inspect` and `aubs convert` as users run them: exit codes, stderr, JSON keys.
#include "cli_support.h"
#include "io_test_support.h"
#include "test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using aubs::test::CliRun;
using aubs::test::runAubs;
using aubs::test::writeFile;

class TestCliIo : public QObject {
    Q_OBJECT
private slots:
    void inspectsEveryRealFileAsJson()
    {
        const QString real = aubs::test::dataPath(QStringLiteral("real"));
        const QStringList files = {real + QStringLiteral("/livelinkface/alex_rom_3.csv"), real + QStringLiteral("/livelinkface/tc.csv"),
                                   real + QStringLiteral("/openface/OpenFace_Test.csv"), real + QStringLiteral("/video/single_face.mp4")};
        const CliRun r = runAubs(QStringList{QStringLiteral("inspect"), QStringLiteral("--json")} + files);
        QCOMPARE(r.exitCode, 0);
        const QJsonArray a = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(a.size(), 4);
        for (const QJsonValue &v : a)
            for (const char *key : {"path", "format", "channels", "samples", "rate_hz", "duration_s", "invalid_samples"})
                QVERIFY2(v.toObject().contains(QLatin1String(key)), key);
        QCOMPARE(a[0][QLatin1String("format")].toString(), QStringLiteral("livelinkface"));
        QCOMPARE(a[0][QLatin1String("samples")].toInt(), 4030);
        QCOMPARE(a[0][QLatin1String("rate_hz")].toDouble(), 30.0);
        QVERIFY(std::abs(a[0][QLatin1String("duration_s")].toDouble() - (134.0 + (54.561 - 31.652) / 60 + 1.0 / 30)) < 1e-6);
        QCOMPARE(a[1][QLatin1String("format")].toString(), QStringLiteral("timecode-table"));
        QCOMPARE(a[1][QLatin1String("entries")].toArray().size(), 2);
        QCOMPARE(a[2][QLatin1String("channels")].toInt(), 429);
        QCOMPARE(a[3][QLatin1String("samples")].toInt(), 72);
        QCOMPARE(a[3][QLatin1String("rate_hz")].toDouble(), 30.0);
        QCOMPARE(a[3][QLatin1String("resolution")].toString(), QStringLiteral("640x360"));
    }

    void badInputExitsTwoWithOneLine()
    {
        QTemporaryDir dir;
        const QString bad = writeFile(dir, QStringLiteral("bad.csv"), "JawOpen,EyeBlinkLeft\n0.1,0.2\n0.1,zz\n");
        const CliRun r = runAubs({QStringLiteral("inspect"), bad});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(r.err.contains(bad.toUtf8() + ":3:2:"));
        QCOMPARE(runAubs({QStringLiteral("inspect")}).exitCode, 2);
        QCOMPARE(runAubs({QStringLiteral("convert"), bad}).exitCode, 2);
        const CliRun au = runAubs({QStringLiteral("convert"), aubs::test::dataPath(QStringLiteral("real/openface/OpenFace_Test.csv")),
                             dir.filePath(QStringLiteral("x.csv"))});
        QCOMPARE(au.exitCode, 2);
        QVERIFY(au.err.contains("not blend shapes"));
    }

    void helpOnEachCommand()
    {
        for (const char *cmd : {"inspect", "convert"}) {
            const CliRun r = runAubs({QLatin1String(cmd), QStringLiteral("--help")});
            QCOMPARE(r.exitCode, 0);
            QVERIFY(r.out.contains("Usage: aubs " + QByteArray(cmd)));
        }
    }

    void convertsBothWays()
    {
        QTemporaryDir dir;
        const QString in = aubs::test::dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv"));
        const QString paper = dir.filePath(QStringLiteral("paper.csv"));
        QCOMPARE(runAubs({QStringLiteral("convert"), in, paper, QStringLiteral("--format"), QStringLiteral("plain")}).exitCode, 0);
        const QString llf = dir.filePath(QStringLiteral("llf.csv"));
        QCOMPARE(runAubs({QStringLiteral("convert"), paper, llf}).exitCode, 0);
        const CliRun r = runAubs({QStringLiteral("inspect"), QStringLiteral("--json"), paper, llf});
        const QJsonArray a = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(a[0][QLatin1String("format")].toString(), QStringLiteral("plain"));
        QCOMPARE(a[0][QLatin1String("channels")].toInt(), 52);
        QCOMPARE(a[0][QLatin1String("samples")].toInt(), 328);
        QCOMPARE(a[1][QLatin1String("format")].toString(), QStringLiteral("livelinkface"));
        QCOMPARE(a[1][QLatin1String("channels")].toInt(), 61);
        QCOMPARE(a[1][QLatin1String("rate_hz")].toDouble(), 60.0);
        QCOMPARE(runAubs({QStringLiteral("convert"), in, llf, QStringLiteral("--format"), QStringLiteral("fbx")}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestCliIo)
#include "test_cli_io.moc"
