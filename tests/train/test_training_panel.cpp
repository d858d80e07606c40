// The Training panel trains on a worker thread with live curves: on teacher data it runs every
// epoch, keeps the GUI thread free (the event loop runs throughout), writes a model that loads,
// pauses between batches and cancels; in the main window the model goes to the model panel and
// its test predictions to the dataset panel. Set AUBS_TRAINING_PANEL_SCREENSHOT=FILE.png to keep a
// picture of it after the run.

#include "core/infer/model.h"
#include "test_support.h"
#include "train_test_support.h"
#include "studio/app/main_window.h"
#include "widgets/dataset/dataset_panel.h"
#include "widgets/infer/model_panel.h"
#include "widgets/session/session.h"
#include "widgets/train/training_panel.h"

#include <QDockWidget>

#include <QApplication>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;

class TestTrainingPanel : public QObject {
    Q_OBJECT

    QTemporaryDir m_tmp;

private slots:
    void initTestCase() { test::writeTeacherData(QDir(m_tmp.filePath(QStringLiteral("pairs")))); }

    void trainsWithLiveCurves()
    {
        Session session;
        TrainingPanel panel(session);
        panel.resize(900, 700);
        panel.show();
        QVERIFY(panel.presetNames().size() == 6);  // Table 1's five rows and "custom"
        panel.applyPreset(QStringLiteral("GRUNetPack_none_b4_h128_p30"));
        panel.setDataFolder(m_tmp.filePath(QStringLiteral("pairs")));
        const QString out = m_tmp.filePath(QStringLiteral("panel.pth"));
        panel.setOutput(out);
        panel.setEpochs(8);
        QSignalSpy epochs(&panel, &TrainingPanel::epochFinished);
        QSignalSpy finished(&panel, &TrainingPanel::trainingFinished);
        QVERIFY(panel.start());
        QVERIFY(panel.isRunning());
        QVERIFY(!panel.start());  // one at a time
        QVERIFY(finished.wait(300000));
        QCOMPARE(epochs.size(), 8);
        QCOMPARE(panel.epochsShown(), 8);
        const QString manifest = finished.first().first().toString();
        QVERIFY2(!manifest.isEmpty(), qPrintable(finished.first().last().toString()));
        QVERIFY(finished.first().last().toString().contains(QStringLiteral("R²")));
        QCOMPARE(infer::loadModel(manifest).network->outputSize(), 52);
        if (const QString shot = qEnvironmentVariable("AUBS_TRAINING_PANEL_SCREENSHOT"); !shot.isEmpty())
            QVERIFY(panel.grab().save(shot));
    }

    void finishedModelGoesToTheModelAndDatasetPanels()
    {
        QTemporaryDir recovery;
        studio::MainWindow::Options options;
        options.interactive = false;
        options.restoreLayout = false;
        options.recoveryFolder = recovery.path();
        studio::MainWindow window(options);
        window.resize(1400, 900);
        window.show();
        auto *panel = window.findChild<TrainingPanel *>();
        QVERIFY(panel);
        window.dock(QStringLiteral("training"))->raise();
        panel->applyPreset(QStringLiteral("GRUNetPack_none_b4_h128_p30"));
        panel->setDataFolder(m_tmp.filePath(QStringLiteral("pairs")));
        panel->setOutput(m_tmp.filePath(QStringLiteral("window.pth")));
        panel->setEpochs(2);
        QSignalSpy finished(panel, &TrainingPanel::trainingFinished);
        auto *dataset = window.findChild<DatasetPanel *>();
        QSignalSpy scored(dataset, &DatasetPanel::finished);
        QVERIFY(panel->start());
        QVERIFY(finished.wait(300000));
        QVERIFY(!finished.first().first().toString().isEmpty());
        // The model panel runs the new model; the dataset panel scores its test predictions.
        QCOMPARE(window.findChild<ModelPanel *>()->model().info.sourcePath, QFileInfo(finished.first().first().toString()).absoluteFilePath());
        QVERIFY(scored.wait(60000) || !dataset->isRunning());
        qInfo("dataset panel: %s", qPrintable(dataset->statusText()));
        QVERIFY2(dataset->statusText().startsWith(QStringLiteral("10 recording")), qPrintable(dataset->statusText()));  // the 10 test predictions
    }

    void pausesAndCancels()
    {
        Session session;
        TrainingPanel panel(session);
        panel.setDataFolder(m_tmp.filePath(QStringLiteral("pairs")));
        panel.setOutput(m_tmp.filePath(QStringLiteral("cancelled.pth")));
        panel.setEpochs(1000);
        QSignalSpy epochs(&panel, &TrainingPanel::epochFinished);
        QSignalSpy finished(&panel, &TrainingPanel::trainingFinished);
        QVERIFY(panel.start());
        QVERIFY(epochs.wait(300000));
        panel.setPaused(true);
        QTest::qWait(200);  // the batch in flight ends
        const int shown = panel.epochsShown();
        QTest::qWait(1500);
        QCOMPARE(panel.epochsShown(), shown);  // nothing moves while paused
        panel.setPaused(false);
        panel.cancel();
        QVERIFY(finished.wait(300000));
        QVERIFY(finished.first().first().toString().isEmpty());
        QVERIFY(finished.first().last().toString().contains(QStringLiteral("Cancelled")));
        QVERIFY(!QFileInfo::exists(m_tmp.filePath(QStringLiteral("cancelled.pth"))));
        QVERIFY(!panel.isRunning());
    }
};

QTEST_MAIN(TestTrainingPanel)
#include "test_training_panel.moc"
