// Crash-safe work: the real studio binary (aubs-studio) is started on a project and killed with
// SIGKILL at random moments while it edits and saves in a loop (its AUBS_TEST_EDIT_LOOP hook, see
// studio/app/main.cpp: the edits go through the session's undoable edit path, the saves through
// File > Save's path, the autosave through its own timer). After every kill:
//   - during saves: the project on disk parses and is the last version the studio reported saved
//     or the one it was saving (never a torn or empty file);
//   - during edits: the recovery file the studio leaves is found by the same RecoveryStore calls
//     the studio makes at start (pending, restore) and holds at least the edits autosaved before
//     the kill; the project on disk is untouched.
// The random seed is printed; AUBS_TEST_SEED=N repeats a run.

#include "core/io/file_error.h"
#include "core/project/project.h"
#include "core/project/recovery.h"
#include "test_support.h"

#include <QDirIterator>
#include <QFile>
#include <QProcess>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;

namespace {

constexpr int kSaveKills = 12;
constexpr int kEditKills = 6;

// What the studio printed before it died: the last step of each kind ("saved 12" -> 12).
struct Progress {
    int edited = 0, saved = 0, autosaved = 0;
};

Progress parse(const QByteArray &out)
{
    Progress p;
    static const QRegularExpression line(QStringLiteral("^(edited|saved|autosaved) (\\d+)$"),
                                         QRegularExpression::MultilineOption);
    for (auto it = line.globalMatch(QString::fromUtf8(out)); it.hasNext();) {
        const auto m = it.next();
        const int k = m.captured(2).toInt();
        int &slot = m.captured(1) == QLatin1String("edited") ? p.edited : m.captured(1) == QLatin1String("saved") ? p.saved : p.autosaved;
        slot = std::max(slot, k);
    }
    return p;
}

int offsetStep(const Project &project)
{
    return int(std::lround(project.recording.tracks.at(0).offsetSeconds * 1000.0));
}

}  // namespace

class TestCrashSafeWork : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    QString m_project;
    Project m_initial;  // offset 0
    QRandomGenerator m_random;

    // Starts the studio on the project in loop mode and SIGKILLs it a random time (up to maxDelayMs)
    // after it first printed `firstLine`. Returns what it printed.
    QByteArray runAndKill(const QString &mode, const QString &home, const char *firstLine, int maxDelayMs)
    {
        QProcess studio;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), qEnvironmentVariable("QT_QPA_PLATFORM", "offscreen"));
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), home);  // layout, recent files
        env.insert(QStringLiteral("XDG_DATA_HOME"), home);    // the recovery folder
        env.insert(QStringLiteral("AUBS_TEST_EDIT_LOOP"), mode);
        studio.setProcessEnvironment(env);
        studio.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        studio.start(QStringLiteral(AUBS_STUDIO_EXE), {QStringLiteral("--open"), m_project});
        QByteArray out;
        QElapsedTimer started;
        started.start();
        while (!out.contains(firstLine)) {
            if (studio.state() == QProcess::NotRunning || started.elapsed() > 120000) {
                qWarning() << "studio output:" << out;
                return {};
            }
            studio.waitForReadyRead(200);
            out += studio.readAllStandardOutput();
        }
        QElapsedTimer waited;
        waited.start();
        const int delay = int(m_random.bounded(maxDelayMs));
        while (waited.elapsed() < delay) {
            studio.waitForReadyRead(std::max(1, int(delay - waited.elapsed())));
            out += studio.readAllStandardOutput();
        }
        studio.kill();  // SIGKILL: no handler, no cleanup
        studio.waitForFinished(10000);
        out += studio.readAllStandardOutput();  // lines written before the kill are in the pipe
        return out;
    }

private slots:
    void initTestCase()
    {
        const quint32 seed = qEnvironmentVariableIsSet("AUBS_TEST_SEED") ? quint32(qEnvironmentVariableIntValue("AUBS_TEST_SEED"))
                                                                         : QRandomGenerator::system()->generate();
        qInfo("seed %u (AUBS_TEST_SEED=%u repeats this run)", seed, seed);
        m_random.seed(seed);
        QVERIFY(m_dir.isValid());
        const QString track = m_dir.filePath(QStringLiteral("take.csv"));
        QVERIFY(QFile::copy(test::dataPath(QStringLiteral("real/livelinkface/MySlate_3_Jason_Millers_iPhone.csv")), track));
        m_initial.recording.tracks.push_back(readRecordingTrack(track));
        // 4 MB that every save writes again (a top-level key of a newer schema, kept verbatim):
        // saves then take most of the loop's time, so the random kills land inside them.
        m_initial.unknownKeys.insert(QStringLiteral("x_hardening_padding"), QString(4 << 20, QLatin1Char('x')));
        m_project = m_dir.filePath(QStringLiteral("work.aubs"));
        saveProject(m_initial, m_project);
    }

    void killDuringSaves()
    {
        int duringSave = 0;  // kills after an edit and before its save returned
        for (int run = 0; run < kSaveKills; ++run) {
            const QTemporaryDir home;
            const Progress p = parse(runAndKill(QStringLiteral("save"), home.path(), "saved 1\n", 300));
            QVERIFY2(p.saved >= 1, "the studio never saved");
            LoadedProject onDisk;
            try {
                onDisk = loadProject(m_project);
            } catch (const FileError &e) {
                QFAIL(qPrintable(QStringLiteral("run %1: the project on disk does not parse: %2").arg(run).arg(e.toString())));
            }
            QVERIFY(onDisk.missing.empty());
            const int step = offsetStep(onDisk.project);
            // Old or new: the last save reported, or the one under way when the kill came.
            QVERIFY2(step == p.saved || step == p.saved + 1,
                     qPrintable(QStringLiteral("run %1: on disk step %2, last saved %3").arg(run).arg(step).arg(p.saved)));
            QCOMPARE(onDisk.project.unknownKeys.value(QStringLiteral("x_hardening_padding")).toString().size(), qsizetype(4 << 20));
            duringSave += p.edited > p.saved ? 1 : 0;
        }
        qInfo("%d kills, %d of them between an edit and the end of its save", kSaveKills, duringSave);
    }

    void autosaveRestoresEditsAfterKill()
    {
        saveProject(m_initial, m_project);  // offset 0: the loop's first edit (1 ms) is a change
        const QByteArray before = [&] {
            QFile f(m_project);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        for (int run = 0; run < kEditKills; ++run) {
            const QTemporaryDir home;
            // Autosave comes 2 s after an edit: kill anywhere in the next two cycles.
            const Progress p = parse(runAndKill(QStringLiteral("edit"), home.path(), "autosaved 1\n", 4500));
            QVERIFY2(p.autosaved >= 1, "the studio never autosaved");

            QString folder;
            for (QDirIterator it(home.path(), {QStringLiteral("recovery")}, QDir::Dirs, QDirIterator::Subdirectories); it.hasNext();)
                folder = it.next();
            QVERIFY2(!folder.isEmpty(), "no recovery folder");
            RecoveryStore store(folder);  // what the next studio does at start
            const std::vector<RecoveryEntry> pending = store.pending();
            QCOMPARE(pending.size(), size_t(1));
            QCOMPARE(QFileInfo(pending.front().originalProject).canonicalFilePath(), QFileInfo(m_project).canonicalFilePath());
            const LoadedProject restored = store.restore(pending.front());
            const int step = offsetStep(restored.project);
            QVERIFY2(step >= p.autosaved && step <= p.edited,
                     qPrintable(QStringLiteral("run %1: recovered step %2, autosaved %3, edited %4").arg(run).arg(step).arg(p.autosaved).arg(p.edited)));
            QFile f(m_project);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(f.readAll(), before);  // edits only: the project file itself never changed
        }
    }
};

QTEST_GUILESS_MAIN(TestCrashSafeWork)
#include "test_crash_safe_work.moc"
