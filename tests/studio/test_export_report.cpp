// File > Export report: the dialog writes the same report as `aubs report` (HTML with inline SVG
// plots of the chosen shapes, the data folder, the PDF) for the current recording and for the
// dataset panel's data set, in the background, and can be cancelled.
#include "../widgets/dataset_fixtures.h"
#include "test_support.h"

#include "core/annotation/annotation_json.h"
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

    // The metrics panel's annotation restriction is offered for the current recording and, kept
    // checked, scores the report only inside (or outside) those annotations.
    void currentRecordingInsideAnnotations()
    {
        Session session;
        openRecording(session, 5);
        annotation::AnnotationSet set;
        annotation::Tier tier(QStringLiteral("speech"));
        tier.assign({{0, 0.5, 1.0, QStringLiteral("talk"), {}, {}, {}, {}}});
        set.addTier(tier);
        session.setAnnotations(annotation::toJson(set), QStringLiteral("annotate"));

        const auto reportFrames = [&](const AnnotationRestriction &restriction, bool keep, const QString &name) -> int {
            studio::ExportReportDialog dialog(session, std::nullopt, restriction);
            if (!dialog.restrictionBox()->isVisibleTo(&dialog))
                return -1;
            dialog.restrictionBox()->setChecked(keep);
            dialog.pdfBox()->setChecked(false);
            const QString out = m_dir.filePath(name + QStringLiteral("/report.html"));
            QDir().mkpath(QFileInfo(out).path());
            dialog.outputEdit()->setText(out);
            QSignalSpy done(&dialog, &studio::ExportReportDialog::exported);
            if (!dialog.start() || !done.wait(60000) || !dialog.outcome().error.isEmpty())
                return -2;
            const QJsonObject metrics =
                QJsonDocument::fromJson(readAll(m_dir.filePath(name + QStringLiteral("/report-data/metrics.json"))).toUtf8()).object();
            return metrics.value(QStringLiteral("recordings")).toArray().at(0).toObject().value(QStringLiteral("frames")).toInt();
        };
        // 90 frames at 60 Hz; "talk" holds [0.5, 1.0) s: frames 30..59.
        QCOMPARE(reportFrames({}, true, QStringLiteral("none")), -1);  // nothing to offer
        QCOMPARE(reportFrames({QStringLiteral("speech"), QStringLiteral("talk"), false}, false, QStringLiteral("unchecked")), 90);
        QCOMPARE(reportFrames({QStringLiteral("speech"), QStringLiteral("talk"), false}, true, QStringLiteral("inside")), 30);
        QCOMPARE(reportFrames({QStringLiteral("speech"), QString(), true}, true, QStringLiteral("outside")), 60);
        QVERIFY(readAll(m_dir.filePath(QStringLiteral("inside/report.html"))).contains(QStringLiteral("scored inside speech: talk")));

        // A selection that leaves nothing is refused with the reason, before anything is written.
        annotation::Tier all(QStringLiteral("everything"));
        all.assign({{0, 0.0, 2.0, QStringLiteral("x"), {}, {}, {}, {}}});
        set.addTier(all);
        session.setAnnotations(annotation::toJson(set), QStringLiteral("annotate"));
        studio::ExportReportDialog dialog(session, std::nullopt, {QStringLiteral("everything"), QString(), true});
        dialog.outputEdit()->setText(m_dir.filePath(QStringLiteral("nothing.html")));
        QVERIFY(!dialog.start());
        QVERIFY2(dialog.message().contains(QStringLiteral("leaves no time")), qPrintable(dialog.message()));
        QVERIFY(!QFileInfo::exists(m_dir.filePath(QStringLiteral("nothing.html"))));

        // Annotations are on the clock: with both tracks 0.5 s late, [1.25, 2) s of the clock is
        // the ground truth's [0.75, 1.5) s, frames 45..89 (not 75..89).
        QVERIFY(session.setTrackOffset(0, 0.5));
        QVERIFY(session.setTrackOffset(1, 0.5));
        annotation::Tier late(QStringLiteral("late"));
        late.assign({{0, 1.25, 2.0, QStringLiteral("x"), {}, {}, {}, {}}});
        set.addTier(late);
        session.setAnnotations(annotation::toJson(set), QStringLiteral("annotate"));
        QCOMPARE(reportFrames({QStringLiteral("late"), QString(), false}, true, QStringLiteral("late")), 45);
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
