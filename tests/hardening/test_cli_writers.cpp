// Issue 18, "Nothing lost": the built `aubs` run as a user would, on copies of real files. Every
// output given onto an input is refused before anything is read and leaves the input byte for
// byte as it was; writes to a device go through it; a full device, a full tmpfs, a full or closed
// stdout fail with the system's reason and leave no partial file; read-only outputs are refused
// unless --force, which keeps their mode.

#include "cli_support.h"
#include "test_support.h"

#include <QCryptographicHash>
#include <QDirIterator>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <sys/mount.h>
#include <sys/stat.h>

using aubs::test::CliRun;
using aubs::test::dataPath;
using aubs::test::runAubs;

namespace {

// Every file under root with its SHA-256, to compare before and after a command.
QMap<QString, QByteArray> digests(const QString &root)
{
    QMap<QString, QByteArray> out;
    QDirIterator it(root, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile f(path);
        if (f.open(QIODevice::ReadOnly))
            out.insert(QDir(root).relativeFilePath(path), QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256));
    }
    return out;
}

void copy(const QString &from, const QString &to)
{
    QDir().mkpath(QFileInfo(to).path());
    QVERIFY2(QFile::copy(from, to), qPrintable(from + " -> " + to));
}

// Runs aubs with stdout sent to a file (or device) and the arguments as given.
CliRun runWithStdout(const QStringList &args, const QString &stdoutPath)
{
    QProcess p;
    p.setStandardOutputFile(stdoutPath);
    p.start(QStringLiteral(AUBS_CLI), args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, {}, p.readAllStandardError()};
}

}  // namespace

class CliWriters : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_inputs;  // the copies every command of outputOntoInput gets

    QString in(const QString &name) const { return QDir(m_inputs).filePath(name); }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_inputs = m_dir.filePath(QStringLiteral("inputs"));
        copy(dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv")), in(QStringLiteral("gt/take.csv")));
        copy(dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv")), in(QStringLiteral("pred/_pred_take.csv")));
        copy(dataPath(QStringLiteral("real/openface/OpenFace_Test.csv")), in(QStringLiteral("of/OpenFace_Test.csv")));
        copy(dataPath(QStringLiteral("real/openface/OpenFace_Test.csv")), in(QStringLiteral("of/_pred_OpenFace_Test.csv")));
        copy(dataPath(QStringLiteral("real/video/single_face.mp4")), in(QStringLiteral("video/a.mp4")));
        copy(dataPath(QStringLiteral("real/video/single_face.mp4")), in(QStringLiteral("video/b.mp4")));
        copy(dataPath(QStringLiteral("annotation/elan_session.eaf")), in(QStringLiteral("eaf/session.eaf")));
        const QString pairs = dataPath(QStringLiteral("align/pairs"));
        QDirIterator it(pairs, QDir::Files, QDirIterator::Subdirectories);
        while (it.hasNext()) {
            const QString f = it.next();
            copy(f, in(QStringLiteral("pairs/") + QDir(pairs).relativeFilePath(f)));
        }
    }

    // Issue 18.1: each command given one of its inputs as its output.
    void outputOntoInput_data()
    {
        QTest::addColumn<QStringList>("args");
        const auto row = [](const char *name, const QStringList &a) { QTest::newRow(name) << a; };
        const QString gt = in(QStringLiteral("gt/take.csv")), pred = in(QStringLiteral("pred/_pred_take.csv"));
        const QString of = in(QStringLiteral("of/OpenFace_Test.csv")), eaf = in(QStringLiteral("eaf/session.eaf"));
        const QString va = in(QStringLiteral("video/a.mp4")), vb = in(QStringLiteral("video/b.mp4"));
        const QString ofDir = in(QStringLiteral("pairs/openface")), arDir = in(QStringLiteral("pairs/arkit"));
        const QString ofPairFile = QDir(ofDir).filePath(QDir(ofDir).entryList({QStringLiteral("*.csv")}, QDir::Files).value(0));
        row("convert IN IN", {QStringLiteral("convert"), gt, gt});
        row("convert onto another spelling of IN", {QStringLiteral("convert"), gt, in(QStringLiteral("gt/../gt/./take.csv"))});
        row("lag --out onto an OpenFace input", {QStringLiteral("lag"), QStringLiteral("--openface-dir"), ofDir, QStringLiteral("--arkit-dir"),
                                                  arDir, QStringLiteral("--out"), ofPairFile});
        row("lag --export-aligned into an input folder", {QStringLiteral("lag"), QStringLiteral("--openface-dir"), ofDir,
                                                          QStringLiteral("--arkit-dir"), arDir, QStringLiteral("--out"),
                                                          m_dir.filePath(QStringLiteral("lag.csv")), QStringLiteral("--export-aligned"), ofDir});
        row("metrics --out onto the ground truth", {QStringLiteral("metrics"), QStringLiteral("--gt"), gt, QStringLiteral("--pred"), pred,
                                                    QStringLiteral("--out"), gt});
        row("metrics --out into the prediction folder", {QStringLiteral("metrics"), QStringLiteral("--gt"), in(QStringLiteral("gt")),
                                                         QStringLiteral("--pred"), in(QStringLiteral("pred")), QStringLiteral("--out"), pred});
        row("report --out onto the ground truth", {QStringLiteral("report"), QStringLiteral("--gt"), gt, QStringLiteral("--pred"), pred,
                                                   QStringLiteral("--out"), gt, QStringLiteral("--no-pdf")});
        row("infer --out onto --openface", {QStringLiteral("infer"), QStringLiteral("--model"), QStringLiteral("baseline"),
                                            QStringLiteral("--openface"), of, QStringLiteral("--out"), of});
        row("infer --out DIR = --openface DIR", {QStringLiteral("infer"), QStringLiteral("--model"), QStringLiteral("baseline"),
                                                 QStringLiteral("--openface"), in(QStringLiteral("of")), QStringLiteral("--out"),
                                                 in(QStringLiteral("of"))});
        row("compare-video --out onto a video", {QStringLiteral("compare-video"), va, vb, QStringLiteral("--out"), vb});
        row("compare-video --diff-video onto a video", {QStringLiteral("compare-video"), va, vb, QStringLiteral("--diff-video"), va});
        row("annotate export --out onto the .eaf", {QStringLiteral("annotate"), QStringLiteral("export"), QStringLiteral("--eaf"), eaf,
                                                    QStringLiteral("--out"), eaf});
        row("annotate auto --out onto its input", {QStringLiteral("annotate"), QStringLiteral("auto"), QStringLiteral("--openface"), of,
                                                   QStringLiteral("--out"), of});
        row("render --video V --out V", {QStringLiteral("render"), QStringLiteral("--weights"), gt, QStringLiteral("--side-by-side"), pred,
                                         QStringLiteral("--video"), va, QStringLiteral("--out"), va});
        row("merge --out onto a shard", {QStringLiteral("merge"), gt, QStringLiteral("--out"), gt});
    }

    void outputOntoInput()
    {
        QFETCH(QStringList, args);
        const auto before = digests(m_inputs);
        const CliRun r = runAubs(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("an output never replaces an input") || r.err.contains("could replace inputs"), r.err.constData());
        QCOMPARE(digests(m_inputs), before);  // byte-identical, nothing added or removed
    }

    // 18.2: a device is written through, never replaced by a plain file.
    void devices()
    {
        const QString gt = in(QStringLiteral("gt/take.csv"));
        CliRun r = runAubs({QStringLiteral("convert"), gt, QStringLiteral("/dev/null")});
        QCOMPARE(r.exitCode, 0);
        r = runAubs({QStringLiteral("convert"), gt, QStringLiteral("/dev/full")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("/dev/full: cannot write: No space left on device"), r.err.constData());
        r = runAubs({QStringLiteral("lag"), QStringLiteral("--openface-dir"), in(QStringLiteral("pairs/openface")), QStringLiteral("--arkit-dir"),
                     in(QStringLiteral("pairs/arkit")), QStringLiteral("--out"), QStringLiteral("/dev/null")});
        QCOMPARE(r.exitCode, 0);
        for (const char *dev : {"/dev/null", "/dev/full"}) {
            struct stat st {};
            QCOMPARE(::stat(dev, &st), 0);
            QVERIFY2(S_ISCHR(st.st_mode), dev);
        }
    }

    // 18.3: a write error is never success; stdout included.
    void writeErrors()
    {
        const QString gt = in(QStringLiteral("gt/take.csv")), pred = in(QStringLiteral("pred/_pred_take.csv"));
        // (metrics --out and merge --out write through core/metrics/metrics_result.cpp, which the
        // issue-20 restructuring converts; see docs/hardening.md, "Writers".)
        CliRun r = runAubs({QStringLiteral("lag"), QStringLiteral("--openface-dir"), in(QStringLiteral("pairs/openface")), QStringLiteral("--arkit-dir"),
                            in(QStringLiteral("pairs/arkit")), QStringLiteral("--out"), QStringLiteral("/dev/full")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        r = runAubs({QStringLiteral("annotate"), QStringLiteral("export"), QStringLiteral("--eaf"), in(QStringLiteral("eaf/session.eaf")),
                     QStringLiteral("--out"), QStringLiteral("/dev/full")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        r = runWithStdout({QStringLiteral("inspect"), gt}, QStringLiteral("/dev/full"));
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("standard output: cannot write: No space left on device"), r.err.constData());
        r = runWithStdout({QStringLiteral("metrics"), QStringLiteral("--gt"), gt, QStringLiteral("--pred"), pred, QStringLiteral("--json")},
                          QStringLiteral("/dev/full"));
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        r = runWithStdout({QStringLiteral("--help")}, QStringLiteral("/dev/full"));
        QCOMPARE(r.exitCode, 1);
        // A closed stdout (sh: >&-).
        QProcess sh;
        sh.start(QStringLiteral("/bin/sh"), {QStringLiteral("-c"), QStringLiteral("exec \"$0\" inspect \"$1\" >&-"), QStringLiteral(AUBS_CLI), gt});
        QVERIFY(sh.waitForFinished(60000));
        QCOMPARE(sh.exitCode(), 1);
        QVERIFY2(sh.readAllStandardError().contains("standard output: cannot write: Bad file descriptor"), "closed stdout");
    }

    // 18.4: a full disk says so and leaves the old file, and no fragment of the new one.
    void fullDisk()
    {
        const QString mountPoint = m_dir.filePath(QStringLiteral("small"));
        QVERIFY(QDir().mkpath(mountPoint));
        if (::mount("tmpfs", QFile::encodeName(mountPoint).constData(), "tmpfs", 0, "size=64k") != 0)
            AUBS_SKIP_UNLESS_CI(QStringLiteral("cannot mount a tmpfs here (needs root): %1").arg(QString::fromLocal8Bit(strerror(errno))));
        const auto unmount = qScopeGuard([&] { ::umount(QFile::encodeName(mountPoint).constData()); });
        const QString old = QDir(mountPoint).filePath(QStringLiteral("old.csv"));
        {
            QFile f(old);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("old contents\n");
        }
        const QString gt = in(QStringLiteral("gt/take.csv")), pred = in(QStringLiteral("pred/_pred_take.csv"));
        // The converted take is about 4x the tmpfs: the disk fills during the write.
        CliRun r = runAubs({QStringLiteral("convert"), gt, old});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        r = runAubs({QStringLiteral("convert"), gt, QDir(mountPoint).filePath(QStringLiteral("new.csv"))});
        QCOMPARE(r.exitCode, 2);
        // Filled to the last byte: even the smallest output fails.
        {
            QFile filler(QDir(mountPoint).filePath(QStringLiteral("filler")));
            QVERIFY(filler.open(QIODevice::WriteOnly));
            const QByteArray block(1024, 'x');
            while (filler.write(block) == block.size() && filler.flush()) {
            }
        }
        r = runAubs({QStringLiteral("annotate"), QStringLiteral("export"), QStringLiteral("--eaf"), in(QStringLiteral("eaf/session.eaf")),
                     QStringLiteral("--out"), QDir(mountPoint).filePath(QStringLiteral("a.tsv"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        r = runAubs({QStringLiteral("compare-video"), in(QStringLiteral("video/a.mp4")), in(QStringLiteral("video/b.mp4")),
                     QStringLiteral("--max-frames"), QStringLiteral("3"), QStringLiteral("--out"), QDir(mountPoint).filePath(QStringLiteral("c.csv"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        r = runAubs({QStringLiteral("report"), QStringLiteral("--gt"), gt, QStringLiteral("--pred"), pred, QStringLiteral("--bootstrap"),
                     QStringLiteral("0"), QStringLiteral("--no-pdf"), QStringLiteral("--out"), QDir(mountPoint).filePath(QStringLiteral("r.html"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("No space left on device"), r.err.constData());
        QFile f(old);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("old contents\n"));
        QCOMPARE(QDir(mountPoint).entryList(QDir::Files | QDir::Hidden), (QStringList{QStringLiteral("filler"), QStringLiteral("old.csv")}));
    }

    // 18.10: a read-only output is refused unless --force, which keeps its mode.
    void readOnlyOutput()
    {
        const QString out = m_dir.filePath(QStringLiteral("readonly.csv"));
        {
            QFile f(out);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("keep\n");
        }
        QCOMPARE(::chmod(QFile::encodeName(out).constData(), 0444), 0);
        const QString gt = in(QStringLiteral("gt/take.csv"));
        CliRun r = runAubs({QStringLiteral("convert"), gt, out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("is read-only (mode 0444): not replaced"), r.err.constData());
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("keep\n"));
        f.close();
        r = runAubs({QStringLiteral("convert"), gt, out, QStringLiteral("--force")});
        QCOMPARE(r.exitCode, 0);
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(out).constData(), &st), 0);
        QCOMPARE(int(st.st_mode & 07777), 0444);
        QVERIFY(QFileInfo(out).size() > 1000);
        QVERIFY(runAubs({QStringLiteral("convert"), QStringLiteral("--help")}).out.contains("--force"));
    }
};

QTEST_GUILESS_MAIN(CliWriters)
#include "test_cli_writers.moc"
