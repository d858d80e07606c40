// The lag panel on a real Session: an AU26 track and a jawOpen track that is AU26 / 5 delayed by
// a known number of frames; estimate + apply lines them up (the offset is the known delay with
// LagEstimate's sign), undo restores the offset, the nudge keys move by exactly a frame or a
// millisecond, a typed offset is applied, and a drag of the curve is one undo step.

#include "core/align/lag_estimator.h"
#include "widgets/align/lag_panel.h"
#include "widgets/session/session.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonObject>
#include <QLineEdit>
#include <QTest>
#include <cmath>
#include <qcustomplot.h>
#include <random>

using namespace aubs;

namespace {

constexpr double kRate = 60.0;
constexpr int kSamples = 1800;  // 30 s
constexpr int kDelayFrames = 12;

// Jaw openings: Gaussian bumps at irregular times with irregular widths and heights (not
// periodic, so the correlation has one clear peak), as AU26 intensity 0-5.
std::vector<double> jawOpenings()
{
    std::mt19937 rng(26);
    std::uniform_real_distribution<double> gap(0.4, 1.6), width(0.05, 0.25), height(0.3, 1.0);
    std::vector<double> x(kSamples, 0.0);
    for (double t = 1.0; t < kSamples / kRate - 1.0; t += gap(rng)) {
        const double w = width(rng), h = height(rng);
        for (int i = 0; i < kSamples; ++i)
            x[size_t(i)] += h * std::exp(-0.5 * std::pow((i / kRate - t) / w, 2));
    }
    for (double &v : x)
        v = 5.0 * std::min(1.0, v);
    return x;
}

RecordingTrack makeTrack(const QString &name, TrackRole role, const QString &channel, const std::vector<double> &values,
                         TrackKind kind)
{
    ChannelMatrix m(kSamples, 1);
    for (int i = 0; i < kSamples; ++i)
        m(i, 0) = float(values[size_t(i)]);
    RecordingTrack rt;
    rt.name = name;
    rt.role = role;
    rt.track = std::make_shared<const Track>(QStringList{channel}, m, regularTimestamps(kSamples, kRate), kRate, kind);
    return rt;
}

// Session: track 0 = AU (AU26_r), track 1 = ground truth (jawOpen = AU26 / 5, kDelayFrames later).
void fill(Session &session)
{
    const std::vector<double> au = jawOpenings();
    std::vector<double> jaw(kSamples, 0.0);
    for (int i = kDelayFrames; i < kSamples; ++i)
        jaw[size_t(i)] = au[size_t(i - kDelayFrames)] / 5.0;
    QVERIFY(session.addTrack(makeTrack("ground truth", TrackRole::GroundTruth, "jawOpen", jaw, TrackKind::BlendShapes)) >= 0);
    QVERIFY(session.addTrack(makeTrack("OpenFace", TrackRole::AuInput, "AU26_r", au, TrackKind::ActionUnits)) >= 0);
}

double offsetOf(const Session &s, int index) { return s.track(index).offsetSeconds; }

}  // namespace

class TestLagPanel : public QObject {
    Q_OBJECT
private slots:
    void defaultsToRolesAndTheJawPair()
    {
        Session session;
        fill(session);
        LagPanel panel(session);
        QCOMPARE(panel.auTrackIndex(), 1);  // the AuInput track, though it is the second
        QCOMPARE(panel.blendShapeTrackIndex(), 0);
        QCOMPARE(panel.channelPairBox()->count(), 1);
        QCOMPARE(panel.channelPairBox()->currentData().toStringList(), (QStringList{"AU26_r", "jawOpen"}));
        QCOMPARE(panel.methodBox()->currentData().toString(), QStringLiteral("ncc-time"));
        // The overlay draws AU26 / 5.
        QCPGraph *au = panel.overlayPlot()->graph(0);
        QCOMPARE(au->data()->size(), kSamples);
        double peak = 0;
        for (const QCPGraphData &d : *au->data())
            peak = std::max(peak, d.value);
        QVERIFY(peak <= 1.0 + 1e-6 && peak > 0.5);
    }

    // The choices of tracks, pair and method live in the project's view settings ("lag"), by
    // name, and come back when the project is opened again.
    void choicesAreSavedWithTheProject()
    {
        Session session;
        fill(session);
        QVERIFY(session.addTrack(makeTrack("OpenFace 2", TrackRole::AuInput, "AU26_r", jawOpenings(), TrackKind::ActionUnits)) >= 0);
        LagPanel panel(session);
        const auto choose = [](QComboBox *box, int index) {
            box->setCurrentIndex(index);
            emit box->activated(index);  // as a user's choice does
        };
        choose(panel.auTrackBox(), panel.auTrackBox()->findText(QStringLiteral("OpenFace 2")));
        choose(panel.methodBox(), panel.methodBox()->findData(QStringLiteral("paper")));
        const QJsonObject saved = session.viewSettings(QStringLiteral("lag"));
        QCOMPARE(saved.value("au_track").toString(), QStringLiteral("OpenFace 2"));
        QCOMPARE(saved.value("blendshape_track").toString(), QStringLiteral("ground truth"));
        QCOMPARE(saved.value("method").toString(), QStringLiteral("paper"));

        Session reopened;
        LagPanel other(reopened);
        reopened.replaceProject(session.project(), QString());
        QCOMPARE(other.auTrackBox()->currentText(), QStringLiteral("OpenFace 2"));
        QCOMPARE(other.auTrackIndex(), 2);
        QCOMPARE(other.methodBox()->currentData().toString(), QStringLiteral("paper"));
        QCOMPARE(other.channelPairBox()->currentData().toStringList(), (QStringList{"AU26_r", "jawOpen"}));
    }

    void estimateApplyUndo_data()
    {
        QTest::addColumn<QString>("method");
        QTest::newRow("ncc-time") << "ncc-time";
        QTest::newRow("ncc") << "ncc";
        QTest::newRow("paper") << "paper";
    }

    void estimateApplyUndo()
    {
        QFETCH(QString, method);
        Session session;
        fill(session);
        LagPanel panel(session);
        panel.methodBox()->setCurrentIndex(panel.methodBox()->findData(method));
        QVERIFY2(panel.estimate(), qPrintable(panel.message()));
        const align::LagEstimate &e = *panel.lastEstimate();
        // The jaw opens kDelayFrames later in the blend-shape track: negative lag (docs/align.md).
        QCOMPARE(e.maxLag, -kDelayFrames);
        QVERIFY(!e.curve.values.empty());
        QVERIFY(panel.lagPlot()->graph(0)->data()->size() > 0);
        QCOMPARE(panel.lagPlot()->graph(1)->data()->size(), 1);  // the peak marker
        QCOMPARE(panel.lagPlot()->graph(1)->data()->at(0)->key, double(-kDelayFrames));

        const int steps = session.undoStack()->count();
        QVERIFY(panel.apply());
        QCOMPARE(session.undoStack()->count(), steps + 1);
        const double expected = -kDelayFrames / kRate;
        QVERIFY2(std::abs(offsetOf(session, 0) - expected) < 1.0 / kRate,
                 qPrintable(QString::number(offsetOf(session, 0))));
        QCOMPARE(offsetOf(session, 1), 0.0);  // the AU track is the reference and stays
        QVERIFY(std::abs(panel.offsetBox()->value() - offsetOf(session, 0)) < 1e-4);
        // The overlay follows: the blend-shape curve now starts at the offset.
        QVERIFY(std::abs(panel.overlayPlot()->graph(1)->data()->at(0)->key - offsetOf(session, 0)) < 1e-9);

        session.undoStack()->undo();
        QCOMPARE(offsetOf(session, 0), 0.0);
        QCOMPARE(panel.overlayPlot()->graph(1)->data()->at(0)->key, 0.0);
    }

    void nudgeKeysMoveByAFrameOrAMillisecond()
    {
        Session session;
        fill(session);
        LagPanel panel(session);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        // Shortcuts reach only the active window (xvfb has no window manager to activate it).
        panel.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&panel));
        panel.overlayPlot()->setFocus();
        QTest::keyClick(panel.overlayPlot(), Qt::Key_BracketRight);
        QCOMPARE(offsetOf(session, 0), 1.0 / 60.0);
        QTest::keyClick(panel.overlayPlot(), Qt::Key_BracketLeft);
        QTest::keyClick(panel.overlayPlot(), Qt::Key_BracketLeft);
        QCOMPARE(offsetOf(session, 0), -1.0 / 60.0);
        QTest::keyClick(panel.overlayPlot(), Qt::Key_BracketRight);
        QCOMPARE(offsetOf(session, 0), 0.0);
        QTest::keyClick(panel.overlayPlot(), Qt::Key_BracketRight, Qt::ShiftModifier);
        QVERIFY(std::abs(offsetOf(session, 0) - 0.001) < 1e-12);
        QTest::keyClick(panel.overlayPlot(), Qt::Key_BracketLeft, Qt::ShiftModifier);
        QTest::keyClick(panel.overlayPlot(), Qt::Key_BracketLeft, Qt::ShiftModifier);
        QVERIFY(std::abs(offsetOf(session, 0) + 0.001) < 1e-12);
        // Each nudge is its own undo step.
        session.undoStack()->undo();
        QVERIFY(std::abs(offsetOf(session, 0)) < 1e-12);
    }

    void typedOffsetIsApplied()
    {
        Session session;
        fill(session);
        LagPanel panel(session);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QDoubleSpinBox *box = panel.offsetBox();
        box->setFocus();
        QLineEdit *edit = box->findChild<QLineEdit *>();
        QVERIFY(edit);
        edit->selectAll();
        QTest::keyClicks(edit, QStringLiteral("-0.25"));
        QCOMPARE(offsetOf(session, 0), 0.0);  // nothing until editing finishes
        QTest::keyClick(edit, Qt::Key_Return);
        QCOMPARE(offsetOf(session, 0), -0.25);
        session.undoStack()->undo();
        QCOMPARE(offsetOf(session, 0), 0.0);
    }

    void draggingTheCurveIsOneUndoStep()
    {
        Session session;
        fill(session);
        LagPanel panel(session);
        panel.resize(900, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QCustomPlot *plot = panel.overlayPlot();
        plot->replot();
        // Grab the blend-shape curve at the top of a jaw opening.
        QCPGraph *bs = plot->graph(1);
        double key = 0, best = -1;
        for (const QCPGraphData &d : *bs->data())
            if (d.key > 2 && d.key < 8 && d.value > best)
                best = d.value, key = d.key;
        const QPoint start(int(std::lround(plot->xAxis->coordToPixel(key))), int(std::lround(plot->yAxis->coordToPixel(best))));
        const double perPixel = plot->xAxis->pixelToCoord(start.x() + 1) - plot->xAxis->pixelToCoord(start.x());
        const int steps = session.undoStack()->count();
        QTest::mousePress(plot, Qt::LeftButton, {}, start);
        for (int dx = 10; dx <= 40; dx += 10) {
            QMouseEvent move(QEvent::MouseMove, QPointF(start + QPoint(-dx, 0)), plot->mapToGlobal(QPointF(start + QPoint(-dx, 0))),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(plot, &move);
        }
        QTest::mouseRelease(plot, Qt::LeftButton, {}, start + QPoint(-40, 0));
        QVERIFY2(std::abs(offsetOf(session, 0) + 40 * perPixel) < 1e-9, qPrintable(QString::number(offsetOf(session, 0))));
        QCOMPARE(session.undoStack()->count(), steps + 1);
        session.undoStack()->undo();
        QCOMPARE(offsetOf(session, 0), 0.0);
        // A press away from the curve pans the view instead of moving the track.
        QTest::mousePress(plot, Qt::LeftButton, {}, QPoint(start.x(), int(plot->yAxis->coordToPixel(1.02))));
        QTest::mouseRelease(plot, Qt::LeftButton, {}, QPoint(start.x() - 40, int(plot->yAxis->coordToPixel(1.02))));
        QCOMPARE(offsetOf(session, 0), 0.0);
    }

    void drawsBothCurvesAndThePeak()
    {
        Session session;
        fill(session);
        LagPanel panel(session);
        panel.resize(900, 700);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.estimate());
        QVERIFY(panel.apply());
        QCoreApplication::processEvents();  // the plots' queued replots
        const QImage image = panel.grab().toImage();
        if (const QByteArray dir = qgetenv("AUBS_TEST_GRAB_DIR"); !dir.isEmpty())
            image.save(QString::fromLocal8Bit(dir) + QStringLiteral("/lag_panel.png"));
        // The orange peak marker and dashed line in the lag plot (Okabe-Ito vermillion).
        const QRect lagArea(panel.lagPlot()->mapTo(&panel, QPoint(0, 0)), panel.lagPlot()->size());
        int orange = 0;
        for (int y = lagArea.top(); y <= lagArea.bottom(); ++y)
            for (int x = lagArea.left(); x <= lagArea.right(); ++x) {
                const QColor c = image.pixelColor(x, y);
                orange += c.red() > 180 && c.green() > 60 && c.green() < 130 && c.blue() < 60;
            }
        QVERIFY2(orange > 20, qPrintable(QString::number(orange)));
    }

    void missingChannelsAreSaidNotCrashed()
    {
        Session session;
        std::vector<double> zeros(kSamples, 0.0);
        QVERIFY(session.addTrack(makeTrack("OpenFace", TrackRole::AuInput, "AU01_r", zeros, TrackKind::ActionUnits)) >= 0);
        QVERIFY(session.addTrack(makeTrack("truth", TrackRole::GroundTruth, "cheekPuff", zeros, TrackKind::BlendShapes)) >= 0);
        LagPanel panel(session);
        QCOMPARE(panel.channelPairBox()->count(), 0);
        QVERIFY(panel.message().contains("channel pairs"));
        QVERIFY(!panel.estimate());
        QVERIFY(!panel.apply());
    }
};

QTEST_MAIN(TestLagPanel)
#include "test_lag_panel.moc"
