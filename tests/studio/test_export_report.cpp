// File > Export report: the dialog writes the same report as `aubs report` (HTML with inline SVG
// plots of the chosen shapes, the data folder, the PDF) for the current recording and for the
// dataset panel's data set, in the background, and can be cancelled.
#include "../widgets/dataset_fixtures.h"
#include "test_support.h"

#include "core/project/project.h"
#include "export_report_dialog.h"
#include "widgets/dataset/dataset_panel.h"
#include "widgets/session/session.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;

namespace {

QString readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

void check(QListWidget *list, const QString &shape)
{
    const auto items = list->findItems(shape, Qt::MatchExactly);
    QCOMPARE(items.size(), 1);
    items.front()->setCheckState(Qt::Checked);
}

}  // namespace

class TestExportReport : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    test::GeneratedDataset m_data;

    void openRecording(Session &session, int i)
    {
        const QString key = test::datasetKey(i);
        RecordingTrack gt = readRecordingTrack(QDir(m_data.groundTruth).filePath(key + ".csv"));
        RecordingTrack pred = readRecordingTrack(QDir(m_data.predictions).filePath("_pred_" + key + ".csv"));
        gt.role = TrackRole::GroundTruth;
        pred.role = TrackRole::Prediction;
        pred.name = QStringLiteral("GRU");
        Project p;
        p.recording.tracks = {gt, pred};
        session.replaceProject(p, QString());
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_data = test::writeDataset(m_dir.filePath(QStringLiteral("data")), 40, 1, 90);
    }

    void currentRecordingReport()
    {
        Session session;
        openRecording(session, 3);
        studio::ExportReportDialog dialog(session, std::nullopt);
        QVERIFY(!dialog.datasetChoice()->isEnabled());
        const QString out = m_dir.filePath(QStringLiteral("one/report.html"));
        QDir().mkpath(QFileInfo(out).path());
        dialog.outputEdit()->setText(out);
        check(dialog.shapeList(), QStringLiteral("jawOpen"));
        check(dialog.shapeList(), QStringLiteral("mouthSmileLeft"));
        QSignalSpy done(&dialog, &studio::ExportReportDialog::exported);
        QVERIFY(dialog.start());
        QVERIFY(dialog.isRunning());
        QVERIFY(done.wait(60000));
        QCOMPARE(done.front().front().toBool(), true);
        QVERIFY2(dialog.outcome().error.isEmpty(), qPrintable(dialog.outcome().error));
        QVERIFY(dialog.openButton()->isEnabled());

        const QString html = readAll(out);
        QVERIFY(html.startsWith(QStringLiteral("<!DOCTYPE html>")) || html.contains(QStringLiteral("<html")));
        QVERIFY2(html.count(QStringLiteral("<svg")) >= 3, "bars, curves and heatmap inline");
        QVERIFY(html.contains(QStringLiteral("jawOpen")));
        QVERIFY(html.contains(QStringLiteral("mouthSmileLeft")));
        QVERIFY(html.contains(test::datasetKey(3)));
        QVERIFY(!html.contains(QStringLiteral("src=\"http")));  // self-contained
        QVERIFY(QFileInfo(m_dir.filePath(QStringLiteral("one/report.pdf"))).size() > 1000);
        const QJsonObject metrics =
            QJsonDocument::fromJson(readAll(m_dir.filePath(QStringLiteral("one/report-data/metrics.json"))).toUtf8()).object();
        QCOMPARE(metrics.value(QStringLiteral("recordings")).toArray().size(), 1);
        QCOMPARE(metrics.value(QStringLiteral("recordings")).toArray().at(0).toObject().value(QStringLiteral("prediction")).toString(),
                 QStringLiteral("GRU"));
    }

    void datasetReportListsFailures()
    {
        Session session;
        DatasetPanel panel(session);
        QSignalSpy loaded(&panel, &DatasetPanel::finished);
        panel.openFolder(m_data.root);
        QVERIFY(loaded.wait(60000));
        studio::ExportReportDialog dialog(session, panel.metricsRequest());
        QVERIFY(dialog.datasetChoice()->isEnabled());
        dialog.datasetChoice()->setChecked(true);
        dialog.pdfBox()->setChecked(false);
        const QString out = m_dir.filePath(QStringLiteral("all/report.html"));
        QDir().mkpath(QFileInfo(out).path());
        dialog.outputEdit()->setText(out);
        QSignalSpy done(&dialog, &studio::ExportReportDialog::exported);
        QVERIFY(dialog.start());
        QVERIFY(done.wait(60000));
        QVERIFY2(dialog.outcome().error.isEmpty(), qPrintable(dialog.outcome().error));
        QCOMPARE(dialog.outcome().problems.size(), 1);  // the corrupt prediction
        const QString html = readAll(out);
        QVERIFY(html.contains(QStringLiteral("<svg")));
        QVERIFY(html.contains(m_data.corruptFiles.front().toHtmlEscaped()) || html.contains(QFileInfo(m_data.corruptFiles.front()).fileName().toHtmlEscaped()));
        QVERIFY(!QFileInfo::exists(m_dir.filePath(QStringLiteral("all/report.pdf"))));
        const QJsonObject metrics =
            QJsonDocument::fromJson(readAll(m_dir.filePath(QStringLiteral("all/report-data/metrics.json"))).toUtf8()).object();
        QCOMPARE(metrics.value(QStringLiteral("recordings")).toArray().size(), 39);
    }

    void explainsWhatIsMissingAndCancels()
    {
        Session session;
        studio::ExportReportDialog empty(session, std::nullopt);
        QVERIFY(!empty.start());
        QVERIFY(empty.message().contains(QStringLiteral("ground-truth")));

        // A large data set, cancelled as soon as it starts: nothing is written.
        const test::GeneratedDataset big = test::writeDataset(m_dir.filePath(QStringLiteral("big")), 600, 0, 200);
        metrics::MetricsRequest request;
        request.pairing.groundTruthPath = big.groundTruth;
        request.pairing.predictions = {{QStringLiteral("pred"), big.predictions, {}}};
        studio::ExportReportDialog dialog(session, request);
        dialog.datasetChoice()->setChecked(true);
        const QString out = m_dir.filePath(QStringLiteral("cancelled.html"));
        dialog.outputEdit()->setText(out);
        QSignalSpy done(&dialog, &studio::ExportReportDialog::exported);
        QVERIFY(dialog.start());
        QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
        QVERIFY(done.wait(60000));
        QCOMPARE(done.front().front().toBool(), false);
        QVERIFY(dialog.outcome().cancelled);
        QVERIFY(!QFileInfo::exists(out));
    }
};

QTEST_MAIN(TestExportReport)
#include "test_export_report.moc"
