// The dataset panel: a generated folder of 1,000 pairs with corrupt files loads in the background
// (results streaming in), lists every error and unpaired file, equals core/metrics, filters and
// sorts, cancels, scores per label where an .eaf lies beside the ground truth, and opens a
// recording in the studio on double-click. The paper's real files when ../shared is there.
#include "dataset_fixtures.h"
#include "test_support.h"

#include "core/annotation/eaf.h"
#include "core/annotation/metrics_windows.h"
#include "core/io/format.h"
#include "core/metrics/aggregate.h"
#include "main_window.h"
#include "widgets/dataset/dataset_filter.h"
#include "widgets/dataset/dataset_model.h"
#include "widgets/dataset/dataset_panel.h"
#include "widgets/dataset/label_metrics_model.h"
#include "widgets/metrics/metric_format.h"
#include "widgets/session/session.h"

#include <QComboBox>
#include <QDockWidget>
#include <QJsonArray>
#include <QProgressBar>
#include <QPushButton>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

using namespace aubs;

namespace {

bool waitFinished(DatasetPanel &panel, int timeoutMs = 120000)
{
    if (!panel.isRunning())
        return true;
    QSignalSpy spy(&panel, &DatasetPanel::finished);
    return spy.wait(timeoutMs);
}

QStringList problemGroups(const DatasetPanel &panel)
{
    QStringList out;
    for (int i = 0; i < panel.problemsTree()->topLevelItemCount(); ++i)
        out << panel.problemsTree()->topLevelItem(i)->text(0);
    return out;
}

int rowOfKey(const DatasetModel &model, const QString &key)
{
    for (int r = 0; r < model.rowCount(); ++r)
        if (model.row(r).key.text == key)
            return r;
    return -1;
}

}  // namespace

class TestDatasetPanel : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    test::GeneratedDataset m_big;
    static constexpr int kPairs = 1000;
    static constexpr int kCorrupt = 4;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_big = test::writeDataset(m_dir.filePath(QStringLiteral("big")), kPairs, kCorrupt);
    }

    void loadsThousandsAndListsErrors()
    {
        Session session;
        DatasetPanel panel(session);
        panel.resize(1000, 700);
        panel.show();
        QSignalSpy batches(&panel, &DatasetPanel::batchArrived);
        panel.openFolder(m_big.root);
        QVERIFY(panel.isRunning());  // returns at once: the work is on other threads
        QVERIFY(waitFinished(panel));
        QVERIFY2(batches.count() > 10, "results arrive chunk by chunk");

        QCOMPARE(panel.model()->rowCount(), kPairs - kCorrupt);
        QCOMPARE(int(panel.failures().size()), kCorrupt);
        for (const QString &bad : m_big.corruptFiles) {
            const auto it = std::find_if(panel.failures().begin(), panel.failures().end(),
                                         [&](const metrics::FileFailure &f) { return f.path == bad; });
            QVERIFY2(it != panel.failures().end(), qPrintable(bad));
            QVERIFY2(it->message.startsWith(bad + QStringLiteral(":4:")), qPrintable(it->message));  // file:line:column
        }
        const QStringList groups = problemGroups(panel);
        QVERIFY2(groups.contains(QStringLiteral("Could not be read (4)")), qPrintable(groups.join('|')));
        QVERIFY(groups.contains(QStringLiteral("Ground truth without prediction (1)")));
        QVERIFY(groups.contains(QStringLiteral("pred: predictions without ground truth (1)")));
        QCOMPARE(panel.progressBar()->value(), kPairs);
        QVERIFY(panel.statusText().contains(QStringLiteral("1000")));

        // Every row is core's number for that pair.
        for (const int i : {kCorrupt, 123, kPairs - 1}) {
            const QString key = test::datasetKey(i);
            const int r = rowOfKey(*panel.model(), key);
            QVERIFY(r >= 0);
            const metrics::RecordingMetrics expected = metrics::evaluate(
                readTrack(QDir(m_big.groundTruth).filePath(key + ".csv")),
                readTrack(QDir(m_big.predictions).filePath("_pred_" + key + ".csv")), {});
            const metrics::RecordingMetrics &got = panel.model()->row(r);
            QCOMPARE(got.key.participant, QStringLiteral("P%1").arg(i % 7));
            QCOMPARE(got.frames, 12);
            QCOMPARE(got.overall.rmse, expected.overall.rmse);
            QCOMPARE(got.overall.r2, expected.overall.r2);
            QCOMPARE(got.overall.precision, expected.overall.precision);
            QCOMPARE(got.overall.recall, expected.overall.recall);
            QCOMPARE(panel.model()->index(r, DatasetModel::Rmse).data().toString(), metricText(expected.overall.rmse));
        }
        // The summary is the paper's mean of the shown rows.
        std::vector<const metrics::RecordingMetrics *> all;
        for (const auto &m : panel.model()->rows())
            all.push_back(&m);
        metrics::BootstrapOptions none;
        none.resamples = 0;
        const metrics::Summary s = metrics::summarise(all, none);
        QVERIFY2(panel.summaryText().contains(QStringLiteral("RMSE %1").arg(metricText(s.mean.rmse))), qPrintable(panel.summaryText()));
        QVERIFY(panel.summaryText().contains(QStringLiteral("996 shown")));
    }

    void filtersAndSorts()
    {
        Session session;
        DatasetPanel panel(session);
        panel.openFolder(m_big.root);
        QVERIFY(waitFinished(panel));
        DatasetFilter *filter = panel.filter();

        panel.filterEdit()->setText(QStringLiteral("s0123"));
        QCOMPARE(filter->rowCount(), 1);
        panel.filterEdit()->clear();
        QCOMPARE(filter->rowCount(), kPairs - kCorrupt);

        // Participants 0..6 and the four volumes were offered as they arrived.
        QCOMPARE(panel.participantBox()->count(), 1 + 7);
        QCOMPARE(panel.volumeBox()->count(), 1 + 4);
        panel.participantBox()->setCurrentIndex(panel.participantBox()->findData(QStringLiteral("P3")));
        panel.volumeBox()->setCurrentIndex(panel.volumeBox()->findData(QStringLiteral("low")));
        int expected = 0;
        for (int i = kCorrupt; i < kPairs; ++i)
            expected += (i % 7 == 3 && i % 4 == 1);
        QCOMPARE(filter->rowCount(), expected);
        for (int r = 0; r < filter->rowCount(); ++r)
            QVERIFY(filter->index(r, DatasetModel::Participant).data().toString() == QLatin1String("P3"));
        QVERIFY(panel.summaryText().contains(QStringLiteral("%1 shown").arg(expected)));
        panel.participantBox()->setCurrentIndex(0);
        panel.volumeBox()->setCurrentIndex(0);

        panel.view()->sortByColumn(DatasetModel::R2, Qt::DescendingOrder);
        for (int r = 1; r < filter->rowCount(); ++r)
            QVERIFY(filter->index(r - 1, DatasetModel::R2).data(kSortRole).toDouble()
                    >= filter->index(r, DatasetModel::R2).data(kSortRole).toDouble());
    }

    void cancelStops()
    {
        Session session;
        DatasetPanel panel(session);
        // Cancel as the first results arrive (a user pressing Cancel early), wherever the worker is.
        bool clicked = false;
        connect(&panel, &DatasetPanel::batchArrived, &panel, [&] {
            if (clicked || panel.model()->rowCount() == 0)
                return;
            QVERIFY(panel.cancelButton()->isEnabled());
            panel.cancelButton()->click();
            clicked = true;
        });
        panel.openFolder(m_big.root);
        QVERIFY(waitFinished(panel, 30000));
        QVERIFY(!panel.isRunning());
        QVERIFY2(panel.model()->rowCount() < kPairs - kCorrupt, qPrintable(QString::number(panel.model()->rowCount())));
        QVERIFY2(panel.statusText().startsWith(QStringLiteral("Cancelled")), qPrintable(panel.statusText()));
        QVERIFY(!panel.cancelButton()->isEnabled());
        // Reload starts over and completes.
        panel.reload();
        QVERIFY(waitFinished(panel));
        QCOMPARE(panel.model()->rowCount(), kPairs - kCorrupt);
    }

    void perLabelWhereAnnotated()
    {
        const test::GeneratedDataset small = test::writeDataset(m_dir.filePath(QStringLiteral("labels")), 6, 0, 120);
        // ELAN files for two recordings: "speech" with labels talk/laugh, on the ground truth's clock.
        for (int i : {1, 4}) {
            annotation::AnnotationSet set;
            annotation::Tier tier(QStringLiteral("speech"));
            tier.assign({{0, 0.2, 0.9, QStringLiteral("talk"), {}, {}, {}, {}},
                         {0, 1.2, 1.6, QStringLiteral("laugh"), {}, {}, {}, {}}});
            set.addTier(tier);
            annotation::writeEaf(set, QDir(small.groundTruth).filePath(test::datasetKey(i) + QStringLiteral(".eaf")));
        }
        Session session;
        DatasetPanel panel(session);
        panel.openFolder(small.root);
        QVERIFY(waitFinished(panel));
        QCOMPARE(panel.model()->rowCount(), 6);
        LabelMetricsModel *labels = panel.labelModel();
        QCOMPARE(labels->rowCount(), 2);  // pred x speech x {laugh, talk}
        for (int r = 0; r < 2; ++r) {
            const LabelMetricsModel::Row &row = labels->row(r);
            QCOMPARE(row.tier, QStringLiteral("speech"));
            QCOMPARE(row.summary.recordings, 2);
            const bool talk = row.label == QLatin1String("talk");
            metrics::MetricOptions o;
            o.align.intervals = annotation::toMetricsIntervals(talk ? annotation::IntervalList{{0.2, 0.9}}
                                                                    : annotation::IntervalList{{1.2, 1.6}});
            double rmse = 0;
            for (int i : {1, 4}) {
                const QString key = test::datasetKey(i);
                const auto m = metrics::evaluate(readTrack(QDir(small.groundTruth).filePath(key + ".csv")),
                                                 readTrack(QDir(small.predictions).filePath("_pred_" + key + ".csv")), o);
                QCOMPARE(m.frames, talk ? 42 : 24);  // frames 12..53 and 72..95 at 60 Hz
                rmse += m.overall.rmse / 2;
            }
            QCOMPARE(row.summary.frames, qint64(talk ? 84 : 48));
            QVERIFY(std::abs(row.summary.mean.rmse - rmse) < 1e-15);
        }
    }

    void doubleClickOpensTheRecording()
    {
        const test::GeneratedDataset small = test::writeDataset(m_dir.filePath(QStringLiteral("open")), 5, 0, 30);
        annotation::AnnotationSet set;
        annotation::Tier tier(QStringLiteral("speech"));
        tier.assign({{0, 0.1, 0.3, QStringLiteral("talk"), {}, {}, {}, {}}});
        set.addTier(tier);
        annotation::writeEaf(set, QDir(small.groundTruth).filePath(test::datasetKey(2) + QStringLiteral(".eaf")));

        QTemporaryDir recovery;
        studio::MainWindow::Options options;
        options.interactive = false;
        options.restoreLayout = false;
        options.recoveryFolder = recovery.path();
        studio::MainWindow window(options);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto *panel = window.findChild<DatasetPanel *>();
        QVERIFY(panel);
        window.dock(QStringLiteral("dataset"))->raise();
        panel->openFolder(small.root);
        QVERIFY(waitFinished(*panel));
        panel->filterEdit()->setText(QStringLiteral("S0002"));
        QCOMPARE(panel->filter()->rowCount(), 1);

        QTableView *view = panel->view();
        const QRect cell = view->visualRect(panel->filter()->index(0, DatasetModel::Script));
        QVERIFY(!cell.isEmpty());
        QSignalSpy opened(panel, &DatasetPanel::openRequested);
        // A real double-click: QTest's mouseDClick alone lacks the press the view pairs it with.
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, cell.center());
        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, cell.center());
        // The files are read on a worker thread, then the project is handed over.
        QVERIFY2(opened.count() == 1 || opened.wait(10000), qPrintable(panel->statusText() + QString::number(view->isVisible())));

        const Session &session = window.session();
        QCOMPARE(session.recording().key.text, test::datasetKey(2));
        QCOMPARE(session.trackCount(), 2);
        QCOMPARE(session.track(0).role, TrackRole::GroundTruth);
        QCOMPARE(session.track(1).role, TrackRole::Prediction);
        QCOMPARE(session.track(1).name, QStringLiteral("pred"));
        QCOMPARE(session.track(0).track->sampleCount(), 30);
        QCOMPARE(session.track(1).track->source().path, QDir(small.predictions).filePath("_pred_" + test::datasetKey(2) + ".csv"));
        QVERIFY(session.project().annotations.value(QStringLiteral("tiers")).toArray().size() == 1);
    }

    void unreadableFolderIsExplained()
    {
        Session session;
        DatasetPanel panel(session);
        panel.openFolder(m_dir.filePath(QStringLiteral("no such folder")));
        QVERIFY(waitFinished(panel));
        QCOMPARE(panel.model()->rowCount(), 0);
        QVERIFY2(problemGroups(panel).contains(QStringLiteral("Could not open (1)")), qPrintable(problemGroups(panel).join('|')));
        QVERIFY(panel.problemsTree()->topLevelItem(0)->child(0)->text(0).contains(QStringLiteral("no such folder")));
    }

    void paperTestSet()
    {
        AUBS_REQUIRE_SHARED(paper, "data/paper");
        Session session;
        DatasetPanel panel(session);
        panel.openFolder(paper);
        QVERIFY(waitFinished(panel));
        QCOMPARE(panel.model()->rowCount(), 6);
        QVERIFY(panel.failures().empty());
        QCOMPARE(panel.problemsTree()->topLevelItemCount(), 0);
        std::vector<const metrics::RecordingMetrics *> rows;
        for (const auto &m : panel.model()->rows())
            rows.push_back(&m);
        metrics::BootstrapOptions none;
        none.resamples = 0;
        const metrics::Summary s = metrics::summarise(rows, none);
        // tools/metrics/reference_metrics.py (numpy), as in tests/metrics/test_paper_metrics.
        QVERIFY(std::abs(s.mean.rmse - 0.034005162062041) < 1e-9);
        QVERIFY(std::abs(s.mean.r2 - 0.519228931763424) < 1e-9);
        QVERIFY(std::abs(s.mean.precision - 0.808588420744780) < 1e-9);
        QVERIFY(std::abs(s.mean.recall - 0.773681495216603) < 1e-9);
    }
};

QTEST_MAIN(TestDatasetPanel)
#include "test_dataset_panel.moc"
