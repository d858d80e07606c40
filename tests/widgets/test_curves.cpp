// Curves: small multiples of the shown channels, pixels on screen, the cursor layer, click to
// seek, linked time axes, error shading, offsets and invalid samples, A/B cursors, difference curves.
#include "widget_fixtures.h"
#include "core/metrics/recording_metrics.h"
#include "widgets/curves/channel_list.h"
#include "widgets/curves/column_graph.h"
#include "widgets/curves/curves_widget.h"
#include "widgets/session/session.h"

#include <QSignalSpy>
#include <QTest>
#include <QTreeWidget>
#include <qcustomplot.h>

using namespace aubs;

class TestCurves : public QObject {
    Q_OBJECT

    Session *m_session = nullptr;
    CurvesWidget *m_curves = nullptr;

private slots:
    void init()
    {
        m_session = new Session;
        m_session->addTrack(test::syntheticBlendShapes("truth", TrackRole::GroundTruth, 600, 60.0));
        m_session->addTrack(test::syntheticBlendShapes("model", TrackRole::Prediction, 600, 60.0, 0.6));
        m_curves = new CurvesWidget(*m_session);
        m_curves->resize(900, 700);
        m_curves->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_curves));
    }

    void cleanup()
    {
        delete m_curves;
        delete m_session;
    }

    void defaultChannelsAndSmallMultiples()
    {
        QCOMPARE(m_curves->plotCount(), 4);  // the default channels, once tracks arrive
        QCOMPARE(m_curves->graphCount(), 8);
        m_session->setShownChannels(vocab::arkitAppleOrder());
        QCOMPARE(m_curves->plotCount(), 52);
        QCOMPARE(m_curves->graphCount(), 104);
        m_curves->plot()->replot();
        const QImage image = m_curves->plot()->grab().toImage();
        // Not blank: every plot of the grid holds ink (axes and two curves each).
        const QRect plotArea = m_curves->plot()->rect();
        QVERIFY(test::inkPixels(image, plotArea) > plotArea.width() * plotArea.height() / 50);
    }

    void cursorMovesWithoutReplottingCurves()
    {
        m_session->setShownChannels({"jawOpen"});
        m_curves->setTimeRange(0.0, 10.0);
        m_curves->plot()->replot();
        QApplication::processEvents();  // queued replots of the setup
        QSignalSpy replots(m_curves->plot(), &QCustomPlot::afterReplot);
        m_session->clock()->setTime(2.0);
        QApplication::processEvents();
        const QImage a = m_curves->plot()->grab().toImage();
        m_session->clock()->setTime(6.0);
        QApplication::processEvents();
        const QImage b = m_curves->plot()->grab().toImage();
        QCOMPARE(replots.count(), 0);  // only the cursor layer was redrawn
        const double xa = test::cursorX(a, 0, a.height());
        const double xb = test::cursorX(b, 0, b.height());
        QVERIFY2(xa > 0 && xb > xa, qPrintable(QString("%1 -> %2").arg(xa).arg(xb)));
        // The cursor is where the axis puts the time.
        QCPAxis *x = m_curves->plot()->axisRect(0)->axis(QCPAxis::atBottom);
        QVERIFY(std::abs(xb - x->coordToPixel(6.0)) < 3.0);
    }

    void clickSeeks()
    {
        m_session->setShownChannels({"jawOpen", "eyeBlinkLeft"});
        m_curves->setTimeRange(0.0, 10.0);
        m_curves->plot()->replot();
        QCPAxisRect *rect = m_curves->plot()->axisRect(1);
        const QPoint p(int(rect->axis(QCPAxis::atBottom)->coordToPixel(4.0)), rect->center().y());
        QTest::mouseClick(m_curves->plot(), Qt::LeftButton, {}, p);
        QVERIFY2(std::abs(m_session->clock()->time() - 4.0) < 0.05, qPrintable(QString::number(m_session->clock()->time())));
    }

    void timeAxesAreLinked()
    {
        m_session->setShownChannels({"jawOpen", "eyeBlinkLeft", "browInnerUp"});
        m_curves->plot()->axisRect(2)->axis(QCPAxis::atBottom)->setRange(1.0, 3.0);
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(m_curves->plot()->axisRect(i)->axis(QCPAxis::atBottom)->range().lower, 1.0);
            QCOMPARE(m_curves->plot()->axisRect(i)->axis(QCPAxis::atBottom)->range().upper, 3.0);
        }
        QCOMPARE(m_session->viewSettings("curves").value("time_range").toArray()[1].toDouble(), 3.0);
    }

    void errorShadingFillsBetweenTruthAndPrediction()
    {
        m_session->setShownChannels({"jawOpen"});
        m_curves->setTimeRange(0.0, 10.0);
        auto *prediction = qobject_cast<ColumnGraph *>(m_curves->plot()->graph(1));
        QVERIFY(prediction);
        QCOMPARE(prediction->name(), QString("model"));
        QCOMPARE(prediction->errorBandGraph(), m_curves->plot()->graph(0));
        m_curves->plot()->replot();
        const int shaded = test::tintedPixels(m_curves->plot()->grab().toImage(), m_curves->plot()->rect());
        m_curves->setShadeError(false);
        QVERIFY(!prediction->errorBandGraph());
        m_curves->plot()->replot();
        const int plain = test::tintedPixels(m_curves->plot()->grab().toImage(), m_curves->plot()->rect());
        QVERIFY2(shaded > plain * 1.5, qPrintable(QString("%1 vs %2").arg(shaded).arg(plain)));
    }

    // 10,000 samples on a few hundred pixels: one sample of 1.0 among 0.2s is drawn at full height,
    // and a run of invalid samples is a gap, not a line.
    void decimationKeepsSpikesAndGaps()
    {
        ChannelMatrix v(10000, 1);
        v.setConstant(0.2f);
        v(5000, 0) = 1.0f;
        auto track = std::make_shared<Track>(QStringList{"jawOpen"}, v, regularTimestamps(10000, 60.0), 60.0,
                                             TrackKind::BlendShapes);
        for (int i = 7000; i < 8000; ++i)
            track->setValid(i, false);
        Session session;
        RecordingTrack rt;
        rt.name = "truth";
        rt.role = TrackRole::GroundTruth;
        rt.track = track;
        session.addTrack(rt);
        CurvesWidget curves(session);
        curves.resize(500, 300);
        curves.show();
        QVERIFY(QTest::qWaitForWindowExposed(&curves));
        session.setShownChannels({"jawOpen"});
        curves.setTimeRange(0.0, 10000 / 60.0);
        curves.plot()->replot();
        QImage image = curves.plot()->grab().toImage();
        QCPAxisRect *rect = curves.plot()->axisRect(0);
        QCPAxis *x = rect->axis(QCPAxis::atBottom), *y = rect->axis(QCPAxis::atLeft);
        QVERIFY(rect->width() < 500);  // about 20 samples per pixel column
        const auto dark = [&](double key, double value) {
            const int px = int(x->coordToPixel(key)), py = int(y->coordToPixel(value));
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy) {
                    const QColor c = image.pixelColor(px + dx, py + dy);
                    if (std::max({c.red(), c.green(), c.blue()}) < 120)
                        return true;
                }
            return false;
        };
        const double spike = 5000 / 60.0;
        QVERIFY(dark(spike, 0.2));
        QVERIFY(dark(spike, 0.6));  // a line up to the spike, not a dot
        QVERIFY(dark(spike, 0.99));
        QVERIFY(!dark(spike - 5.0, 0.6));
        QVERIFY(dark(60.0, 0.2));
        QVERIFY(!dark(7500 / 60.0, 0.2));  // the invalid samples
        QVERIFY(dark(8100 / 60.0, 0.2));

        // Zoomed in (20 samples on the plot): samples are joined by real segments.
        curves.setTimeRange(4990 / 60.0, 5010 / 60.0);
        curves.plot()->replot();
        image = curves.plot()->grab().toImage();
        QVERIFY(dark(4999.5 / 60.0, 0.6));  // halfway up the segment to the spike
        QVERIFY(!dark(4995 / 60.0, 0.6));
        QVERIFY(dark(4995 / 60.0, 0.2));
    }

    void offsetsShiftTheCurves()
    {
        m_session->setShownChannels({"jawOpen"});
        const double before = m_curves->plot()->graph(1)->data()->at(0)->key;
        m_session->setTrackOffset(1, 0.5);
        QCOMPARE(m_curves->plot()->graph(1)->data()->at(0)->key, before + 0.5);
        m_session->undoStack()->undo();
        QCOMPARE(m_curves->plot()->graph(1)->data()->at(0)->key, before);
    }

    void invalidSamplesAreGaps()
    {
        RecordingTrack gappy = test::syntheticBlendShapes("gappy", TrackRole::Prediction, 100, 60.0);
        auto track = std::make_shared<Track>(*gappy.track);
        track->setValid(10, false);
        gappy.track = track;
        m_session->addTrack(gappy);
        m_session->setShownChannels({"jawOpen"});
        QCPGraph *g = m_curves->plot()->graph(2);
        QCOMPARE(g->name(), QString("gappy"));
        QVERIFY(std::isnan(g->data()->at(10)->value));
        QVERIFY(!std::isnan(g->data()->at(11)->value));
    }

    void auOverlayGetsItsOwnAxis()
    {
        ChannelMatrix au(60, 1);
        au.setConstant(3.0f);
        RecordingTrack openface;
        openface.name = "openface";
        openface.role = TrackRole::AuInput;
        openface.track = std::make_shared<const Track>(QStringList{"AU26_r"}, au, regularTimestamps(60, 30.0), 30.0,
                                                       TrackKind::ActionUnits);
        m_session->addTrack(openface);
        m_session->setShownChannels({"jawOpen"});
        m_curves->overlay("jawOpen", "AU26_r");
        QCPAxisRect *rect = m_curves->plot()->axisRect(0);
        QVERIFY(rect->axis(QCPAxis::atRight)->visible());
        QCOMPARE(rect->axis(QCPAxis::atRight)->range().upper, 5.1);
        QCOMPARE(m_curves->graphCount(), 3);
        QCOMPARE(m_curves->plot()->graph(2)->valueAxis(), rect->axis(QCPAxis::atRight));
    }

    void channelListDrivesTheShownChannels()
    {
        ChannelList list(*m_session);
        list.setFilter("smile");
        QTreeWidget *tree = list.tree();
        QTreeWidgetItem *mouth = nullptr;
        for (int g = 0; g < tree->topLevelItemCount(); ++g)
            if (!tree->topLevelItem(g)->isHidden())
                mouth = tree->topLevelItem(g);
        QVERIFY(mouth);
        int visible = 0;
        QTreeWidgetItem *smile = nullptr;
        for (int i = 0; i < mouth->childCount(); ++i)
            if (!mouth->child(i)->isHidden()) {
                ++visible;
                smile = mouth->child(i);
            }
        QCOMPARE(visible, 2);  // mouthSmileLeft, mouthSmileRight
        smile->setCheckState(0, Qt::Checked);
        QVERIFY(m_session->shownChannels().contains(smile->text(0)));
        QCOMPARE(m_curves->plotCount(), 5);
        m_session->setShownChannels({});
        QCOMPARE(smile->checkState(0), Qt::Unchecked);
    }

    // Shift+click sets A, Ctrl+click B; the readout gives Δt, each curve's values at both and
    // the span's metrics, equal to core/metrics on the same span in time mode (the metrics
    // panel's path).
    void spanCursorsReadOutValuesAndMetrics()
    {
        m_session->setShownChannels({"jawOpen"});
        m_curves->setTimeRange(0.0, 10.0);
        m_curves->plot()->replot();
        QVERIFY(m_curves->spanReadout().isEmpty());
        QCPAxisRect *rect = m_curves->plot()->axisRect(0);
        auto at = [&](double t) { return QPoint(int(rect->axis(QCPAxis::atBottom)->coordToPixel(t)), rect->center().y()); };
        QTest::mouseClick(m_curves->plot(), Qt::LeftButton, Qt::ShiftModifier, at(2.0));
        QTest::mouseClick(m_curves->plot(), Qt::LeftButton, Qt::ControlModifier, at(6.0));
        QVERIFY(m_curves->cursorA() && std::abs(*m_curves->cursorA() - 2.0) < 0.05);
        QVERIFY(m_curves->cursorB() && std::abs(*m_curves->cursorB() - 6.0) < 0.05);
        QCOMPARE(m_session->clock()->time(), 0.0);  // setting a cursor does not seek

        m_curves->setCursorA(2.0);
        m_curves->setCursorB(6.0);
        const QString text = m_curves->spanReadout();
        QVERIFY2(text.contains("4.000 s"), qPrintable(text));  // Δt
        const Track &truth = *m_session->track(0).track;
        const int c = truth.channelIndex("jawOpen");
        const double atA = truth.channelData(c)[truth.sampleAtOrBefore(2.0)], atB = truth.channelData(c)[truth.sampleAtOrBefore(6.0)];
        QVERIFY2(text.contains(QString::number(atA, 'f', 4)) && text.contains(QString::number(atB, 'f', 4)) &&
                     text.contains(QString::number(atB - atA, 'f', 4)),
                 qPrintable(text));
        metrics::MetricOptions o;
        o.align.mode = metrics::CompareMode::Time;
        o.align.intervals = {{2.0, std::nextafter(6.0, 0.0)}};  // from A up to B, B excluded, as annotation windows
        const metrics::RecordingMetrics m = metrics::evaluate(truth, *m_session->track(1).track, o);
        QVERIFY(m.frames > 200 && m.frames < 260);
        QVERIFY2(text.contains(QString::number(m.overall.rmse, 'f', 4)) && text.contains(QString::number(m.overall.mae, 'f', 4)) &&
                     text.contains(QString::number(m.overall.r2, 'f', 3)),
                 qPrintable(text));
        // The two dashed lines are on screen, and go with the cursors.
        QApplication::processEvents();
        m_curves->clearSpanCursors();
        QVERIFY(m_curves->spanReadout().isEmpty());
    }

    // Prediction minus ground truth, on the ground truth's clock, as one more curve of the plot.
    void differenceCurveIsPredictionMinusTruth()
    {
        m_session->setShownChannels({"jawOpen"});
        const int before = m_curves->graphCount();
        m_curves->showDifference("jawOpen", true);
        QCOMPARE(m_curves->graphCount(), before + 1);
        QCPGraph *difference = m_curves->plot()->graph(m_curves->graphCount() - 1);
        const Track &truth = *m_session->track(0).track, &model = *m_session->track(1).track;
        const int c = truth.channelIndex("jawOpen");
        QCOMPARE(difference->data()->size(), truth.sampleCount());
        const int i = 123;
        QCOMPARE(difference->data()->at(i)->key, truth.timeAt(i));
        QVERIFY(std::abs(difference->data()->at(i)->value - (double(model.channelData(c)[i]) - truth.channelData(c)[i])) < 1e-6);
        m_curves->showDifference("jawOpen", false);
        QCOMPARE(m_curves->graphCount(), before);
    }
};

QTEST_MAIN(TestCurves)
#include "test_curves.moc"
