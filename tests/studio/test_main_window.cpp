// The studio window end to end: the demo opens with every panel filled, playback shortcuts move
// the clock, edits undo and redo, bad files are reported by name, autosave is recovered after a
// crash, and `aubs-studio --screenshot` renders real pixels that follow --seek.
#include "autosave.h"
#include "main_window.h"
#include "test_support.h"

#include "widgets/curves/curves_widget.h"
#include "widgets/video/video_widget.h"

#include <QDockWidget>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

#include <sys/mount.h>

using namespace aubs;
using studio::MainWindow;

namespace {

MainWindow::Options quietOptions(const QString &recovery)
{
    MainWindow::Options o;
    o.recoveryFolder = recovery;
    o.interactive = false;
    o.restoreLayout = false;
    return o;
}

// Pixel columns of the video panel whose colours vary (a picture, not a flat placeholder).
double distinctGreys(const QImage &image)
{
    QSet<int> greys;
    for (int y = 0; y < image.height(); y += 4)
        for (int x = 0; x < image.width(); x += 4)
            greys.insert(qGray(image.pixel(x, y)));
    return greys.size();
}

}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT

    QTemporaryDir m_recovery;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);  // recent files and layout in a test location
        QVERIFY(qputenv("AUBS_DEMO_DIR", AUBS_SOURCE_DIR "/resources/demo"));
    }

    void demoOpensWithEveryPanel()
    {
        MainWindow window(quietOptions(m_recovery.path()));
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openDemo(), qPrintable(window.errors().join('\n')));
        Session &s = window.session();
        QCOMPARE(s.trackCount(), 4);
        QCOMPARE(s.track(0).role, TrackRole::GroundTruth);
        QCOMPARE(s.track(1).role, TrackRole::Video);
        QCOMPARE(s.track(2).role, TrackRole::AuInput);
        QCOMPARE(s.track(2).track->nominalRate(), 30.0);  // the demo project re-times OpenFace
        QCOMPARE(s.track(3).role, TrackRole::Prediction);
        QVERIFY(!s.track(3).producedBy.isEmpty());  // the UI says which model made it
        for (const char *id : {"video", "channels", "curves", "timeline"})
            QVERIFY2(window.dock(id) && window.dock(id)->isVisible(), id);
        auto *curves = window.findChild<CurvesWidget *>();
        QCOMPARE(curves->plotCount(), 4);  // the demo's view settings
        QCOMPARE(curves->visibleTo(), 20.0);

        s.clock()->setTime(5.0);
        QVERIFY(window.settle());
        auto *video = window.findChild<VideoWidget *>();
        QCOMPARE(video->shownFrame(), 119);  // 5 s at 23.976 fps
        QVERIFY(distinctGreys(video->grab().toImage()) > 40);
    }

    void shortcutsUndoAndRedo()
    {
        MainWindow window(quietOptions(m_recovery.path()));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openDemo());
        Session &s = window.session();
        s.setSelectedTrack(0);  // Live Link Face: 30 samples/s
        s.clock()->setTime(2.0);
        window.activateWindow();
        QTest::keyClick(&window, Qt::Key_Right);
        QCOMPARE(s.frameAt(s.clock()->time()), qint64(61));
        QTest::keyClick(&window, Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(s.frameAt(s.clock()->time()), qint64(91));
        QTest::keyClick(&window, Qt::Key_Left);
        QCOMPARE(s.frameAt(s.clock()->time()), qint64(90));
        QTest::keyClick(&window, Qt::Key_End);
        QCOMPARE(s.clock()->time(), s.clock()->rangeEnd());
        QTest::keyClick(&window, Qt::Key_Home);
        QCOMPARE(s.clock()->time(), s.clock()->rangeStart());
        QTest::keyClick(&window, Qt::Key_Space);
        QVERIFY(s.clock()->isPlaying());
        QTest::keyClick(&window, Qt::Key_Space);
        QVERIFY(!s.clock()->isPlaying());

        QVERIFY(!window.isWindowModified());
        QVERIFY(s.setTrackOffset(1, 0.75));
        QVERIFY(window.isWindowModified());
        QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(s.track(1).offsetSeconds, 0.0);
        QVERIFY(!window.isWindowModified());
        const QKeyCombination redo = QKeySequence(QKeySequence::Redo)[0];  // the platform's own key
        QTest::keyClick(&window, redo.key(), redo.keyboardModifiers());
        QCOMPARE(s.track(1).offsetSeconds, 0.75);
    }

    void filesAreAddedAndBadOnesNamed()
    {
        MainWindow window(quietOptions(m_recovery.path()));
        QTemporaryDir dir;
        const QString bad = dir.filePath("garbage.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("a,b\n1,2\n");
        f.close();
        const QString demo = AUBS_SOURCE_DIR "/resources/demo/";
        QVERIFY(!window.openPaths({demo + "S07-001.csv", bad, demo + "WolfgangLanger_Pexels.mp4"}));
        QCOMPARE(window.session().trackCount(), 2);  // the good files are in, as one undo step
        QCOMPARE(window.session().undoStack()->count(), 1);
        QCOMPARE(window.errors().size(), 1);
        QVERIFY(window.errors().front().contains("garbage.csv"));
    }

    void saveReopenAndRecoverAfterACrash()
    {
        QTemporaryDir work, recovery;
        const QString project = work.filePath("take.aubs");
        {
            MainWindow window(quietOptions(recovery.path()));
            QVERIFY(window.openDemo());
            QVERIFY(window.saveProjectAs(project));
            QVERIFY(!window.session().isModified());
            QVERIFY(window.session().setTrackOffset(1, 2.5));
            QVERIFY(window.session().renameTrack(0, "capture"));
            QVERIFY(window.autosave().saveNow());
            // The window goes away without closeEvent: as after a crash, the recovery file stays.
        }
        MainWindow next(quietOptions(recovery.path()));
        QVERIFY(next.offerRecovery());
        QCOMPARE(next.session().track(1).offsetSeconds, 2.5);
        QCOMPARE(next.session().track(0).name, QString("capture"));
        QCOMPARE(next.session().projectPath(), project);
        QVERIFY(next.session().isModified());
        QVERIFY(next.autosave().store().pending().empty());  // recovered once, not offered again

        // The saved project on disk is the state before the crash's edits.
        MainWindow reopened(quietOptions(recovery.path()));
        QVERIFY(reopened.openProject(project));
        QCOMPARE(reopened.session().track(1).offsetSeconds, 0.0);
        QCOMPARE(reopened.session().track(0).name, QString("Live Link Face (S07-001)"));
    }

    // Issue 18: Save As onto a file the project was read from is refused and the file kept; a
    // full disk during a save is reported, leaves no partial file and loses no edit.
    void saveNeverDestroysASourceOrLosesWork()
    {
        QTemporaryDir work, recovery;
        // Save As adds ".aubs" to a name without it; a link with that name reaches the capture.
        const QString capture = work.filePath("capture.csv"), link = work.filePath("take.aubs");
        QVERIFY(QFile::copy(AUBS_SOURCE_DIR "/resources/demo/S07-001.csv", capture));
        QVERIFY(QFile::link(capture, link));
        QFile original(capture);
        QVERIFY(original.open(QIODevice::ReadOnly));
        const QByteArray bytes = original.readAll();
        original.close();
        MainWindow window(quietOptions(recovery.path()));
        QVERIFY(window.openPaths({capture}));
        QVERIFY(window.session().setTrackOffset(0, 1.5));
        QVERIFY(!window.saveProjectAs(link));
        QVERIFY(window.errors().back().contains("an output never replaces an input"));
        QVERIFY(original.open(QIODevice::ReadOnly));
        QCOMPARE(original.readAll(), bytes);
        original.close();
        QVERIFY(window.session().isModified());

        const QString small = work.filePath("small");
        QVERIFY(QDir().mkpath(small));
        if (::mount("tmpfs", QFile::encodeName(small).constData(), "tmpfs", 0, "size=64k") != 0)
            AUBS_SKIP_UNLESS_CI(QStringLiteral("cannot mount a tmpfs here (needs root)"));
        const auto unmount = qScopeGuard([&] { ::umount(QFile::encodeName(small).constData()); });
        {
            QFile filler(QDir(small).filePath("filler"));
            QVERIFY(filler.open(QIODevice::WriteOnly));
            const QByteArray block(1024, 'x');
            while (filler.write(block) == block.size() && filler.flush()) {
            }
        }
        QVERIFY(!window.saveProjectAs(QDir(small).filePath("take.aubs")));
        QVERIFY2(window.errors().back().contains("No space left on device"), qPrintable(window.errors().back()));
        QCOMPARE(QDir(small).entryList(QDir::Files | QDir::Hidden), QStringList{"filler"});
        QVERIFY(window.session().isModified());  // the edit is still there, still unsaved
        QCOMPARE(window.session().track(0).offsetSeconds, 1.5);
        QVERIFY(window.session().projectPath().isEmpty());
    }

    void screenshotCommandRendersAndFollowsSeek()
    {
        QTemporaryDir dir;
        auto shoot = [&](double seek, const QString &name) {
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert("QT_QPA_PLATFORM", qEnvironmentVariable("QT_QPA_PLATFORM", "offscreen"));
            env.insert("XDG_CONFIG_HOME", dir.path());
            env.insert("XDG_DATA_HOME", dir.path());
            p.setProcessEnvironment(env);
            p.start(AUBS_STUDIO_EXE, {"--open", AUBS_SOURCE_DIR "/resources/demo/demo.aubs", "--seek", QString::number(seek),
                                      "--size", "1200x800", "--screenshot", dir.filePath(name)});
            p.waitForFinished(60000);
            if (p.exitCode() != 0)
                qWarning() << p.readAllStandardError();
            return p.exitCode() == 0 ? QImage(dir.filePath(name)) : QImage();
        };
        const QImage a = shoot(2.0, "a.png");
        const QImage b = shoot(12.0, "b.png");
        QVERIFY(!a.isNull() && !b.isNull());
        QCOMPARE(a.size(), QSize(1200, 800));
        // The video panel (top left) shows a picture, and a different frame at another time.
        const QRect videoArea(10, 40, 350, 180);
        QVERIFY(distinctGreys(a.copy(videoArea)) > 40);
        QVERIFY(a.copy(videoArea) != b.copy(videoArea));
        // The curves (right) are drawn, and their cursor moved right with the seek.
        const QRect curvesArea(a.width() * 31 / 100, 60, a.width() * 69 / 100 - 10, a.height() / 2);
        auto redColumn = [](const QImage &img, const QRect &r) {
            double sum = 0;
            int n = 0;
            for (int y = r.top(); y < r.bottom(); ++y)
                for (int x = r.left(); x < r.right(); ++x) {
                    const QColor c = img.pixelColor(x, y);
                    if (c.red() > 180 && c.green() < 80 && c.blue() < 80)
                        sum += x, ++n;
                }
            return n ? sum / n : -1.0;
        };
        const double xa = redColumn(a, curvesArea), xb = redColumn(b, curvesArea);
        QVERIFY2(xa > 0 && xb > xa + 100, qPrintable(QString("%1 -> %2").arg(xa).arg(xb)));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
