// The one atomic writer (core/io/atomic_write.h): all-or-nothing files, devices written in place,
// modes kept, read-only files and folders refused, outputs onto inputs refused.

#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "test_support.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

#include <sys/stat.h>
#include <unistd.h>

using namespace aubs;

namespace {

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

int modeOf(const QString &path)
{
    struct stat st {};
    return ::stat(QFile::encodeName(path).constData(), &st) == 0 ? int(st.st_mode & 07777) : -1;
}

QString errorOf(const std::function<void()> &f)
{
    try {
        f();
    } catch (const FileError &e) {
        return e.toString();
    }
    return {};
}

}  // namespace

class TestAtomicWrite : public QObject {
    Q_OBJECT

private slots:
    void writesNewFileWithUmaskMode()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("out.csv"));
        const mode_t mask = ::umask(022);
        writeFileAtomically(path, "a,b\n1,2\n");
        ::umask(mask);
        QCOMPARE(readAll(path), QByteArray("a,b\n1,2\n"));
        QCOMPARE(modeOf(path), 0644);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);  // no temporary left
    }

    void replacingKeepsTheMode()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("out.csv"));
        writeFileAtomically(path, "old");
        QVERIFY(::chmod(QFile::encodeName(path).constData(), 0640) == 0);
        writeFileAtomically(path, "new");
        QCOMPARE(readAll(path), QByteArray("new"));
        QCOMPARE(modeOf(path), 0640);
    }

    void readOnlyIsRefusedUnlessAllowed()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ro.csv"));
        writeFileAtomically(path, "keep");
        QVERIFY(::chmod(QFile::encodeName(path).constData(), 0444) == 0);
        const QString err = errorOf([&] { writeFileAtomically(path, "lost"); });
        QVERIFY2(err.contains(QStringLiteral("read-only (mode 0444)")), qPrintable(err));
        QCOMPARE(readAll(path), QByteArray("keep"));
        writeFileAtomically(path, "replaced", WriteOptions{true});
        QCOMPARE(readAll(path), QByteArray("replaced"));
        QCOMPARE(modeOf(path), 0444);
    }

    void deviceIsWrittenInPlace()
    {
        writeFileAtomically(QStringLiteral("/dev/null"), "discarded");
        struct stat st {};
        QVERIFY(::stat("/dev/null", &st) == 0);
        QVERIFY(S_ISCHR(st.st_mode));  // still the device, not a regular file
    }

    void fullDeviceFailsWithTheReason()
    {
        if (!QFileInfo::exists(QStringLiteral("/dev/full")))
            AUBS_SKIP_UNLESS_CI(QStringLiteral("no /dev/full on this system"));
        const QString err = errorOf([] { writeFileAtomically(QStringLiteral("/dev/full"), QByteArray(1 << 16, 'x')); });
        QVERIFY2(err.contains(QStringLiteral("No space left on device")), qPrintable(err));
        struct stat st {};
        QVERIFY(::stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode));
    }

    void folderIsRefused()
    {
        QTemporaryDir dir;
        const QString err = errorOf([&] { writeFileAtomically(dir.path(), "x"); });
        QVERIFY2(err.contains(QStringLiteral("is a folder")), qPrintable(err));
    }

    void symlinkIsFollowed()
    {
        QTemporaryDir dir;
        const QString real = dir.filePath(QStringLiteral("real.csv"));
        const QString link = dir.filePath(QStringLiteral("link.csv"));
        writeFileAtomically(real, "old");
        QVERIFY(QFile::link(real, link));
        writeFileAtomically(link, "new");
        QVERIFY(QFileInfo(link).isSymLink());
        QCOMPARE(readAll(real), QByteArray("new"));
    }

    void uncommittedOutputLeavesNothing()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("video.mp4"));
        QString temp;
        {
            AtomicOutput out(path);
            temp = out.writePath();
            QVERIFY(temp.endsWith(QStringLiteral(".mp4")));  // libraries pick the container by extension
            QVERIFY(temp != path);
            QVERIFY(QFileInfo::exists(temp));
        }
        QVERIFY(!QFileInfo::exists(temp));
        QVERIFY(!QFileInfo::exists(path));
    }

    void outputOntoInputIsRefused()
    {
        QTemporaryDir dir;
        const QString input = dir.filePath(QStringLiteral("gt.csv"));
        const QString hard = dir.filePath(QStringLiteral("hard.csv"));
        writeFileAtomically(input, "data");
        QVERIFY(::link(QFile::encodeName(input).constData(), QFile::encodeName(hard).constData()) == 0);
        QVERIFY(sameFile(input, hard));
        const QString other = dir.filePath(QStringLiteral("other.csv"));
        refuseOutputOntoInputs(other, {input});  // a different file is fine
        QString err = errorOf([&] { refuseOutputOntoInputs(hard, {input}); });
        QVERIFY2(err.contains(QStringLiteral("is also an input")), qPrintable(err));
        err = errorOf([&] { refuseOutputOntoInputs(dir.filePath(QStringLiteral("./gt.csv")), {input}); });
        QVERIFY(!err.isEmpty());
    }

    // An input folder: an existing file anywhere inside it is an input; a new file replaces nothing.
    void outputIntoInputFolder()
    {
        QTemporaryDir dir;
        QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral("in/deep"))));
        const QString inside = dir.filePath(QStringLiteral("in/deep/take.csv"));
        writeFileAtomically(inside, "data");
        QString err = errorOf([&] { refuseOutputOntoInputs(inside, {dir.filePath(QStringLiteral("in"))}); });
        QVERIFY2(err.contains(QStringLiteral("is a file inside the input folder")), qPrintable(err));
        refuseOutputOntoInputs(dir.filePath(QStringLiteral("in/new.csv")), {dir.filePath(QStringLiteral("in"))});
        refuseOutputOntoInputs(QString(), {inside});  // no output given
        // Output folders: the input folder itself, one inside it, or one holding it.
        for (const char *folder : {"in", "in/deep/out", "."}) {
            err = errorOf([&] { refuseOutputFolderOntoInputs(dir.filePath(QLatin1String(folder)), {dir.filePath(QStringLiteral("in"))}); });
            QVERIFY2(err.contains(QStringLiteral("could replace inputs")), folder);
        }
        QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral("out"))));
        refuseOutputFolderOntoInputs(dir.filePath(QStringLiteral("out")), {dir.filePath(QStringLiteral("in")), inside});
    }

    // The command line's --force: the process may replace read-only files; the mode is kept.
    void processWideReadOnlyReplacement()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ro.csv"));
        writeFileAtomically(path, "keep");
        QCOMPARE(::chmod(QFile::encodeName(path).constData(), 0444), 0);
        QVERIFY(!errorOf([&] { writeFileAtomically(path, "lost"); }).isEmpty());
        allowReplacingReadOnlyFiles(true);
        writeFileAtomically(path, "replaced");
        allowReplacingReadOnlyFiles(false);
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(path).constData(), &st), 0);
        QCOMPARE(int(st.st_mode & 07777), 0444);
    }
};

QTEST_GUILESS_MAIN(TestAtomicWrite)
#include "test_atomic_write.moc"
