// File > Export report: the dialog writes the same report as `aubs report` (HTML with inline SVG
// plots of the chosen shapes, the data folder, the PDF) for the current recording and for the
// dataset panel's data set, in the background, and can be cancelled.
#include "../widgets/dataset_fixtures.h"
#include "test_support.h"

#include "core/annotation/annotation_json.h"
#include "core/project/project.h"
#include "export_report_dialog.h"
#include "widgets/dataset/dataset_panel.h"
#include "widgets/metrics/metrics_panel.h"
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
#include <cmath>

using namespace aubs;

namespace {

QString readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

// Runs the dialog's export into out (its folder made), without the PDF, and waits for it.
void exportWithoutPdf(studio::ExportReportDialog &dialog, const QString &out)
{
    dialog.pdfBox()->setChecked(false);
    QDir().mkpath(QFileInfo(out).path());
    dialog.outputEdit()->setText(out);
    QSignalSpy done(&dialog, &studio::ExportReportDialog::exported);
    QVERIFY(dialog.start());
    QVERIFY(done.wait(60000));
    QVERIFY2(dialog.outcome().error.isEmpty(), qPrintable(dialog.outcome().error));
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

    // Issue 20: the metrics panel and File > Export report give the same numbers, from the one
    // request of the session: each prediction with its own offset, one of them re-timed by a rate
    // override, in time mode (where offsets and rates change the numbers).
    void panelAndReportAgree()
    {
        Session session;
        openRecording(session, 7);
        RecordingTrack second = readRecordingTrack(QDir(m_data.predictions).filePath("_pred_" + test::datasetKey(8) + ".csv"));
        second.role = TrackRole::Prediction;
        second.name = QStringLiteral("other");
        QCOMPARE(session.addTrack(second), 2);
        QVERIFY(session.setTrackOffset(1, 0.05));
        QVERIFY(session.setTrackOffset(2, -0.1));
        QVERIFY(session.setTrackRate(2, 50.0));

        MetricsPanel panel(session);
        QSignalSpy updated(&panel, &MetricsPanel::updated);
        panel.modeBox()->setCurrentIndex(panel.modeBox()->findData(QStringLiteral("time")));
        QVERIFY(updated.wait(10000));
        while (updated.wait(500)) {  // the last evaluation, after every change above
        }
        const std::vector<metrics::RecordingMetrics> shown = panel.evaluation().results;
        QCOMPARE(int(shown.size()), 2);
        // The offsets and the rate matter here: without them the numbers would be other ones.
        metrics::MetricOptions plain;
        plain.align.mode = metrics::CompareMode::Time;
        for (int p = 0; p < 2; ++p) {
            const RecordingTrack &file = p == 0 ? session.track(1) : second;
            const metrics::RecordingMetrics unshifted = metrics::evaluate(*session.track(0).track, *file.track, plain);
            QVERIFY(unshifted.frames != shown[size_t(p)].frames || unshifted.overall.rmse != shown[size_t(p)].overall.rmse);
        }

        studio::ExportReportDialog dialog(session, std::nullopt);
        dialog.modeBox()->setCurrentIndex(dialog.modeBox()->findData(QStringLiteral("time")));
        exportWithoutPdf(dialog, m_dir.filePath(QStringLiteral("agree/report.html")));
        if (QTest::currentTestFailed())
            return;
        const QJsonArray rows = QJsonDocument::fromJson(readAll(m_dir.filePath(QStringLiteral("agree/report-data/metrics.json"))).toUtf8())
                                    .object()
                                    .value(QStringLiteral("recordings"))
                                    .toArray();
        QCOMPARE(rows.size(), 2);
        for (int p = 0; p < 2; ++p) {
            const QJsonObject row = rows.at(p).toObject();
            const metrics::RecordingMetrics &m = shown[size_t(p)];
            QCOMPARE(row.value(QStringLiteral("prediction")).toString(), m.predictionSet);
            QCOMPARE(row.value(QStringLiteral("frames")).toInt(), m.frames);
            for (const auto &[name, value] : {std::pair{"rmse", m.overall.rmse}, {"mae", m.overall.mae}, {"r2", m.overall.r2},
                                              {"precision", m.overall.precision}, {"recall", m.overall.recall}})
                QVERIFY2(std::isnan(value) ? row.value(QLatin1String(name)).isNull()
                                           : std::abs(row.value(QLatin1String(name)).toDouble() - value) <= 1e-12 * std::max(1.0, std::abs(value)),
                         qPrintable(QStringLiteral("%1 %2: report %3, panel %4")
                                        .arg(m.predictionSet, QLatin1String(name))
                                        .arg(row.value(QLatin1String(name)).toDouble(), 0, 'g', 17)
                                        .arg(value, 0, 'g', 17)));
        }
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
        const QString out = m_dir.filePath(QStringLiteral("all/report.html"));
        exportWithoutPdf(dialog, out);
        if (QTest::currentTestFailed())
            return;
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
