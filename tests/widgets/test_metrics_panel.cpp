// The metrics panel: its numbers are core/metrics' numbers for the session's tracks (summary and
// per shape, paper and time mode, with offsets and annotation windows), sorting, and selecting a
// row shows that shape's curves.
#include "test_support.h"
#include "widget_fixtures.h"

#include "core/annotation/annotation_json.h"
#include "core/io/format.h"
#include "core/metrics/recording_metrics.h"
#include "core/project/project.h"
#include "widgets/metrics/metric_format.h"
#include "widgets/metrics/metrics_panel.h"
#include "widgets/metrics/shape_metrics_model.h"
#include "widgets/session/session.h"

#include <QComboBox>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <cmath>

using namespace aubs;

namespace {

// Waits until the panel shows an evaluation made after now.
bool waitUpdated(MetricsPanel &panel)
{
    QSignalSpy spy(&panel, &MetricsPanel::updated);
    return spy.wait(10000) || spy.count() > 0;
}

void compareScores(const metrics::Scores &a, const metrics::Scores &b)
{
    for (double metrics::Scores::*m : {&metrics::Scores::rmse, &metrics::Scores::mae, &metrics::Scores::r2,
                                       &metrics::Scores::cosine, &metrics::Scores::precision, &metrics::Scores::recall}) {
        if (std::isnan(b.*m))
            QVERIFY(std::isnan(a.*m));
        else
            QCOMPARE(a.*m, b.*m);
    }
}

}  // namespace

class TestMetricsPanel : public QObject {
    Q_OBJECT

    Session *m_session = nullptr;
    MetricsPanel *m_panel = nullptr;

    RecordingTrack predictionWithZeros(const QString &name, double phase)
    {
        // Exact zeros where the wave is low, so precision and recall are not trivially 1.
        RecordingTrack t = test::syntheticBlendShapes(name, TrackRole::Prediction, 600, 60.0, phase);
        ChannelMatrix v = t.track->values();
        for (Eigen::Index i = 0; i < v.size(); ++i)
            if (v.data()[i] < 0.3f)
                v.data()[i] = 0.0f;
        t.track = std::make_shared<const Track>(t.track->channelNames(), v, t.track->timestamps(), 60.0, TrackKind::BlendShapes);
        return t;
    }

private slots:
    void init()
    {
        m_session = new Session;
        m_session->addTrack(test::syntheticBlendShapes("truth", TrackRole::GroundTruth, 600, 60.0));
        m_session->addTrack(predictionWithZeros("model A", 0.6));
        m_session->addTrack(predictionWithZeros("model B", 0.2));
        m_panel = new MetricsPanel(*m_session);
        m_panel->resize(800, 600);
        m_panel->show();
        QVERIFY(waitUpdated(*m_panel));
    }

    void cleanup()
    {
        delete m_panel;
        delete m_session;
    }

    void numbersEqualCore()
    {
        const RecordingEvaluation &e = m_panel->evaluation();
        QCOMPARE(int(e.results.size()), 2);
        QCOMPARE(m_panel->summaryTable()->rowCount(), 2);
        for (int p = 0; p < 2; ++p) {
            const metrics::RecordingMetrics expected =
                metrics::evaluate(*m_session->track(0).track, *m_session->track(p + 1).track, metrics::MetricOptions{});
            const metrics::RecordingMetrics &got = e.results[size_t(p)];
            QCOMPARE(got.predictionSet, m_session->track(p + 1).name);
            QCOMPARE(got.frames, 600);
            compareScores(got.overall, expected.overall);
            // The summary table shows those numbers.
            QCOMPARE(m_panel->summaryTable()->item(p, 0)->text(), got.predictionSet);
            QCOMPARE(m_panel->summaryTable()->item(p, 2)->text(), metricText(expected.overall.rmse));
            QCOMPARE(m_panel->summaryTable()->item(p, 4)->text(), metricText(expected.overall.r2));
            QCOMPARE(m_panel->summaryTable()->item(p, 7)->text(), metricText(expected.overall.recall));
            // Per shape: every one of the 52, equal to core's.
            QCOMPARE(int(got.channels.size()), 52);
            for (size_t c = 0; c < got.channels.size(); ++c) {
                QCOMPARE(got.channels[c].name, expected.channels[c].name);
                compareScores(got.channels[c].scores, expected.channels[c].scores);
                if (!std::isnan(expected.channels[c].scores.pearson))
                    QCOMPARE(got.channels[c].scores.pearson, expected.channels[c].scores.pearson);
            }
        }
        QCOMPARE(m_panel->shapeModel()->rowCount(), 104);
        // The cell of a given shape shows core's number.
        const ShapeMetricsModel *model = m_panel->shapeModel();
        for (int r = 0; r < model->rowCount(); ++r)
            if (model->row(r).name == QLatin1String("jawOpen") && model->predictionOf(r) == QLatin1String("model B"))
                QCOMPARE(model->index(r, ShapeMetricsModel::Rmse).data().toString(),
                         metricText(e.results[1].channels[size_t(vocab::arkitAppleOrder().indexOf(QStringLiteral("jawOpen")))]
                                        .scores.rmse));
    }

    void paperFilesEqualCore()
    {
        AUBS_REQUIRE_SHARED(gtPath, "data/paper/whole_test_dataset/082b6e2e-1998-5c3c-892f-5cef247522d6!low!vowel_4.csv");
        AUBS_REQUIRE_SHARED(predPath, "data/paper/GRUNetPack_RMSELoss_whole/_pred_082b6e2e-1998-5c3c-892f-5cef247522d6!low!vowel_4.csv");
        Project project;
        RecordingTrack gt = readRecordingTrack(gtPath), pred = readRecordingTrack(predPath);
        gt.role = TrackRole::GroundTruth;
        pred.role = TrackRole::Prediction;
        pred.name = QStringLiteral("GRUNetPack");
        project.recording.tracks = {gt, pred};
        m_session->replaceProject(project, QString());
        QVERIFY(waitUpdated(*m_panel));
        QCOMPARE(int(m_panel->evaluation().results.size()), 1);
        const metrics::RecordingMetrics expected = metrics::evaluate(readTrack(gtPath), readTrack(predPath), {});
        compareScores(m_panel->evaluation().results[0].overall, expected.overall);
        // The paper's poor recording (SOURCES.md): R² -0.33.
        QVERIFY(std::abs(m_panel->evaluation().results[0].overall.r2 - -0.3257) < 1e-4);
    }

    void sortingAndSelectionShowCurves()
    {
        QSortFilterProxyModel *proxy = m_panel->shapeProxy();
        m_panel->shapeView()->sortByColumn(ShapeMetricsModel::R2, Qt::AscendingOrder);
        double previous = -std::numeric_limits<double>::infinity();
        for (int r = 0; r < proxy->rowCount(); ++r) {
            const double v = proxy->index(r, ShapeMetricsModel::R2).data(kSortRole).toDouble();
            QVERIFY2(v >= previous, qPrintable(QStringLiteral("row %1").arg(r)));
            previous = v;
        }
        m_panel->shapeView()->sortByColumn(ShapeMetricsModel::Rmse, Qt::DescendingOrder);
        const double top = proxy->index(0, ShapeMetricsModel::Rmse).data(kSortRole).toDouble();
        for (int r = 1; r < proxy->rowCount(); ++r)
            QVERIFY(proxy->index(r, ShapeMetricsModel::Rmse).data(kSortRole).toDouble() <= top);
        m_panel->shapeView()->sortByColumn(ShapeMetricsModel::Shape, Qt::AscendingOrder);
        QVERIFY(proxy->index(0, 0).data().toString() <= proxy->index(proxy->rowCount() - 1, 0).data().toString());

        // Selecting a row (by clicking it) shows that shape's curves.
        const QString shape = proxy->index(5, ShapeMetricsModel::Shape).data().toString();
        const QRect cell = m_panel->shapeView()->visualRect(proxy->index(5, ShapeMetricsModel::Rmse));
        QTest::mouseClick(m_panel->shapeView()->viewport(), Qt::LeftButton, {}, cell.center());
        QCOMPARE(m_session->shownChannels(), QStringList{shape});
    }

    void timeModeFollowsOffsets()
    {
        m_panel->modeBox()->setCurrentIndex(m_panel->modeBox()->findData(QStringLiteral("time")));
        QVERIFY(waitUpdated(*m_panel));
        QVERIFY(m_session->setTrackOffset(1, 0.25));
        QVERIFY(waitUpdated(*m_panel));
        metrics::MetricOptions o;
        o.align.mode = metrics::CompareMode::Time;
        o.align.predictionOffset = 0.25;
        const metrics::RecordingMetrics expected = metrics::evaluate(*m_session->track(0).track, *m_session->track(1).track, o);
        compareScores(m_panel->evaluation().results[0].overall, expected.overall);
        QCOMPARE(m_panel->evaluation().results[0].frames, expected.frames);
        QCOMPARE(expected.frames, 600 - 15);  // the first quarter second of ground truth precedes the prediction
    }

    void restrictedToAnnotations()
    {
        annotation::AnnotationSet set;
        annotation::Tier tier(QStringLiteral("speech"));
        tier.assign({{0, 1.0, 3.0, QStringLiteral("talk"), {}, {}, {}, {}},
                     {0, 5.0, 6.5, QStringLiteral("laugh"), {}, {}, {}, {}}});
        set.addTier(tier);
        m_session->setAnnotations(annotation::toJson(set), QStringLiteral("annotate"));
        QVERIFY(m_panel->restrictionBox()->findData(QStringList{QStringLiteral("speech"), QStringLiteral("talk")}) > 0);

        // Only inside "talk": frames 60..179 of the 60 Hz ground truth ([1, 3) s, half-open).
        m_panel->restrictionBox()->setCurrentIndex(
            m_panel->restrictionBox()->findData(QStringList{QStringLiteral("speech"), QStringLiteral("talk")}));
        QVERIFY(waitUpdated(*m_panel));
        metrics::MetricOptions o;
        o.align.intervals = {{1.0, std::nextafter(3.0, 0.0)}};
        metrics::RecordingMetrics expected = metrics::evaluate(*m_session->track(0).track, *m_session->track(1).track, o);
        QCOMPARE(expected.frames, 120);
        QCOMPARE(m_panel->evaluation().results[0].frames, 120);
        compareScores(m_panel->evaluation().results[0].overall, expected.overall);

        // Everywhere except the whole tier: 600 - 120 - 90 frames.
        m_panel->restrictionBox()->setCurrentIndex(
            m_panel->restrictionBox()->findData(QStringList{QStringLiteral("speech"), QString()}));
        m_panel->insideBox()->setCurrentIndex(1);
        QVERIFY(waitUpdated(*m_panel));
        QCOMPARE(m_panel->evaluation().results[0].frames, 600 - 120 - 90);
        QVERIFY(m_panel->message().contains(QStringLiteral("speech")));
    }

    void explainsWhatIsMissing()
    {
        QVERIFY(m_session->removeTrack(0));
        QVERIFY(waitUpdated(*m_panel));
        QVERIFY(m_panel->evaluation().results.empty());
        QCOMPARE(m_panel->shapeModel()->rowCount(), 0);
        QVERIFY(m_panel->message().contains(QStringLiteral("ground-truth")));
    }
};

QTEST_MAIN(TestMetricsPanel)
#include "test_metrics_panel.moc"
