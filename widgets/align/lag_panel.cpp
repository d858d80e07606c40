#include "lag_panel.h"

#include "core/align/channel_pairs.h"
#include "core/io/file_error.h"
#include "widgets/session/session.h"
#include "widgets/session/track_style.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonObject>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>
#include <cmath>
#include <qcustomplot.h>

namespace aubs {

namespace {

constexpr const char *kSettingsKey = "lag";  // this panel's entry in the project's view settings

// The data of one channel of a session track on the clock (sample time + the track's offset).
void setChannelData(QCPGraph *graph, const RecordingTrack &rt, const QString &channel)
{
    QVector<double> x, y;
    const int c = rt.track ? rt.track->channelIndex(channel) : -1;
    if (c >= 0) {
        const Track &t = *rt.track;
        const double scale = align::channelScale(channel);
        x.reserve(t.sampleCount());
        y.reserve(t.sampleCount());
        for (int i = 0; i < t.sampleCount(); ++i) {
            x.push_back(t.timeAt(i) + rt.offsetSeconds);
            y.push_back(t.value(i, c) * scale);
        }
    }
    graph->setData(x, y, true);
}

QString formatSeconds(double s) { return QString::number(s, 'f', 4); }

}  // namespace

LagPanel::LagPanel(Session &session, QWidget *parent)
    : QWidget(parent), m_session(session), m_auTrack(new QComboBox(this)), m_bsTrack(new QComboBox(this)),
      m_pair(new QComboBox(this)), m_method(new QComboBox(this)), m_offset(new QDoubleSpinBox(this)),
      m_result(new QLabel(this)), m_message(new QLabel(this)), m_overlay(new QCustomPlot(this)),
      m_lagPlot(new QCustomPlot(this))
{
    for (const QString &name : align::presetNames())
        m_method->addItem(name, name);
    // ncc-time works on timestamps, so its offset is right for tracks of different rates: the
    // default for applying in the studio; "paper" reproduces the paper's table.
    m_method->setCurrentIndex(std::max(0, m_method->findData(QStringLiteral("ncc-time"))));
    m_method->setToolTip(tr("paper: the paper's raw cross-correlation on frame indices; ncc: a correlation "
                            "coefficient per lag; ncc-time: ncc on the timestamps (different rates)"));

    m_offset->setRange(-600.0, 600.0);
    m_offset->setDecimals(4);
    m_offset->setSingleStep(0.001);
    m_offset->setSuffix(tr(" s"));
    m_offset->setKeyboardTracking(false);
    m_offset->setToolTip(tr("The blend-shape track's offset on the clock, in seconds"));

    auto *estimateButton = new QPushButton(tr("&Estimate"), this);
    auto *applyButton = new QPushButton(tr("&Apply"), this);
    estimateButton->setToolTip(tr("Estimate the lag with the chosen method (Ctrl+E)"));
    applyButton->setToolTip(tr("Set the estimated offset on the blend-shape track (Ctrl+Return); undoable"));

    auto *form = new QFormLayout;
    form->addRow(tr("AU track"), m_auTrack);
    form->addRow(tr("Blend-shape track"), m_bsTrack);
    form->addRow(tr("Channels"), m_pair);
    auto *methodRow = new QHBoxLayout;
    methodRow->addWidget(m_method, 1);
    methodRow->addWidget(estimateButton);
    methodRow->addWidget(applyButton);
    form->addRow(tr("Method"), methodRow);
    auto *offsetRow = new QHBoxLayout;
    offsetRow->addWidget(m_offset, 1);
    auto *hint = new QLabel(tr("[ ] one frame, Shift+[ ] 1 ms, or drag the blend-shape curve"), this);
    hint->setEnabled(false);
    offsetRow->addWidget(hint);
    form->addRow(tr("Offset"), offsetRow);

    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_result->setWordWrap(true);
    m_message->setWordWrap(true);
    m_message->hide();

    for (QCustomPlot *plot : {m_overlay, m_lagPlot}) {
        plot->setNotAntialiasedElements(QCP::aeAll);
        plot->setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
        plot->setMinimumHeight(120);
    }
    m_overlay->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_overlay->axisRect()->setRangeDrag(Qt::Horizontal);
    m_overlay->axisRect()->setRangeZoom(Qt::Horizontal);
    m_overlay->xAxis->setLabel(tr("clock time (s)"));
    m_overlay->yAxis->setRange(-0.05, 1.05);
    m_auGraph = m_overlay->addGraph();
    m_bsGraph = m_overlay->addGraph();
    m_overlay->legend->setVisible(true);
    m_overlay->legend->setFont(font());
    m_overlay->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    m_cursor = new QCPItemStraightLine(m_overlay);
    m_cursor->setPen(QPen(QColor(220, 30, 30)));
    m_cursor->setSelectable(false);
    m_cursor->point1->setCoords(session.clock()->time(), 0);
    m_cursor->point2->setCoords(session.clock()->time(), 1);

    m_lagPlot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_lagPlot->axisRect()->setRangeDrag(Qt::Horizontal);
    m_lagPlot->axisRect()->setRangeZoom(Qt::Horizontal);
    m_lagPlot->yAxis->setLabel(tr("correlation"));
    m_curveGraph = m_lagPlot->addGraph();
    m_curveGraph->setPen(QPen(QColor(0, 114, 178)));
    m_peakGraph = m_lagPlot->addGraph();
    m_peakGraph->setLineStyle(QCPGraph::lsNone);
    m_peakGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(213, 94, 0), QColor(213, 94, 0), 8));
    m_peakLine = new QCPItemStraightLine(m_lagPlot);
    m_peakLine->setPen(QPen(QColor(213, 94, 0), 1, Qt::DashLine));
    m_peakLabel = new QCPItemText(m_lagPlot);
    m_peakLabel->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_peakLabel->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_peakLabel->position->setCoords(0.01, 0.02);
    m_peakLabel->setColor(QColor(213, 94, 0));

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_result);
    layout->addWidget(m_message);
    layout->addWidget(m_overlay, 3);
    layout->addWidget(m_lagPlot, 2);

    connect(estimateButton, &QPushButton::clicked, this, &LagPanel::estimate);
    connect(applyButton, &QPushButton::clicked, this, &LagPanel::apply);
    const auto shortcut = [this](std::initializer_list<QKeySequence> keys, auto slot) {
        auto *s = new QShortcut(this);
        s->setKeys(keys);
        s->setContext(Qt::WidgetWithChildrenShortcut);
        connect(s, &QShortcut::activated, this, slot);
    };
    shortcut({QKeySequence(Qt::CTRL | Qt::Key_E)}, [this] { estimate(); });
    shortcut({QKeySequence(Qt::CTRL | Qt::Key_Return), QKeySequence(Qt::CTRL | Qt::Key_Enter)}, [this] { apply(); });
    shortcut({QKeySequence(Qt::Key_BracketLeft)}, [this] { nudgeFrames(-1); });
    shortcut({QKeySequence(Qt::Key_BracketRight)}, [this] { nudgeFrames(1); });
    // Shift+[ is "{" on most layouts, and Qt reports either form depending on the platform.
    shortcut({QKeySequence(Qt::SHIFT | Qt::Key_BracketLeft), QKeySequence(Qt::Key_BraceLeft),
              QKeySequence(Qt::SHIFT | Qt::Key_BraceLeft)},
             [this] { nudge(-0.001); });
    shortcut({QKeySequence(Qt::SHIFT | Qt::Key_BracketRight), QKeySequence(Qt::Key_BraceRight),
              QKeySequence(Qt::SHIFT | Qt::Key_BraceRight)},
             [this] { nudge(0.001); });

    connect(m_offset, &QDoubleSpinBox::editingFinished, this, [this] {
        const int bs = blendShapeTrackIndex();
        if (bs >= 0 && std::abs(m_offset->value() - m_session.track(bs).offsetSeconds) > 0.5e-4)
            setBlendShapeOffset(m_offset->value(), false);
    });
    connect(m_auTrack, &QComboBox::activated, this, [this] {
        rebuildPairChoices();
        saveViewSettings();
    });
    connect(m_bsTrack, &QComboBox::activated, this, [this] {
        rebuildPairChoices();
        saveViewSettings();
    });
    connect(m_pair, &QComboBox::activated, this, [this] {
        clearEstimate();
        m_auGraph->data()->clear();  // other channels: fit the axes again
        m_bsGraph->data()->clear();
        refreshOverlay();
        saveViewSettings();
    });
    connect(m_method, &QComboBox::activated, this, [this] {
        clearEstimate();
        saveViewSettings();
    });

    connect(m_overlay, &QCustomPlot::mousePress, this, &LagPanel::onOverlayPress);
    connect(m_overlay, &QCustomPlot::mouseMove, this, &LagPanel::onOverlayMove);
    connect(m_overlay, &QCustomPlot::mouseRelease, this, &LagPanel::onOverlayRelease);

    connect(&session, &Session::tracksChanged, this, &LagPanel::rebuildTrackChoices);
    connect(&session, &Session::trackChanged, this, &LagPanel::rebuildTrackChoices);
    connect(&session, &Session::recordingReplaced, this, &LagPanel::restoreViewSettings);
    connect(&session, &Session::trackOffsetChanged, this, [this](int index) {
        if (index == auTrackIndex() || index == blendShapeTrackIndex()) {
            refreshOverlay();
            refreshOffsetBox();
        }
    });
    connect(session.clock(), &Clock::timeChanged, this, [this](double t) {
        m_cursor->point1->setCoords(t, 0);
        m_cursor->point2->setCoords(t, 1);
        m_overlay->replot(QCustomPlot::rpQueuedReplot);
    });
    restoreViewSettings();
}

LagPanel::~LagPanel()
{
    // The offset box, when it has the focus, emits editingFinished as ~QWidget hides the panel;
    // by then this is no longer a LagPanel (UBSan: member call on a destroyed object).
    m_offset->disconnect(this);
}

void LagPanel::restoreViewSettings()
{
    // The choices are kept by name (track names and channel pairs survive reordering); a name
    // the recording no longer has falls back to the defaults.
    const QJsonObject s = m_session.viewSettings(QLatin1String(kSettingsKey));
    const auto select = [](QComboBox *box, const QString &text) {
        if (const int i = box->findText(text); i >= 0)
            box->setCurrentIndex(i);
    };
    rebuildTrackChoices();
    select(m_auTrack, s.value("au_track").toString());
    select(m_bsTrack, s.value("blendshape_track").toString());
    rebuildPairChoices();
    if (const int i = m_pair->findData(s.value("pair").toVariant().toStringList()); i >= 0) {
        m_pair->setCurrentIndex(i);
        refreshOverlay();
    }
    if (const int i = m_method->findData(s.value("method").toString()); i >= 0)
        m_method->setCurrentIndex(i);
}

void LagPanel::saveViewSettings()
{
    QJsonObject s;
    s.insert("au_track", m_auTrack->currentText());
    s.insert("blendshape_track", m_bsTrack->currentText());
    s.insert("pair", QJsonArray::fromStringList(m_pair->currentData().toStringList()));
    s.insert("method", m_method->currentData().toString());
    m_session.setViewSettings(QLatin1String(kSettingsKey), s);
}

QString LagPanel::message() const { return m_message->isHidden() ? QString() : m_message->text(); }

int LagPanel::auTrackIndex() const { return m_auTrack->currentIndex() < 0 ? -1 : m_auTrack->currentData().toInt(); }

int LagPanel::blendShapeTrackIndex() const
{
    return m_bsTrack->currentIndex() < 0 ? -1 : m_bsTrack->currentData().toInt();
}

void LagPanel::rebuildTrackChoices()
{
    // Keep the choices by name across structure changes (indices move on add/remove).
    const QString au = m_auTrack->currentText(), bs = m_bsTrack->currentText();
    m_auTrack->clear();
    m_bsTrack->clear();
    int firstAu = -1, firstTruth = -1;
    for (int i = 0; i < m_session.trackCount(); ++i) {
        const RecordingTrack &rt = m_session.track(i);
        if (!rt.track)
            continue;  // a video has no channels
        m_auTrack->addItem(rt.name, i);
        m_bsTrack->addItem(rt.name, i);
        if (rt.role == TrackRole::AuInput && firstAu < 0)
            firstAu = m_auTrack->count() - 1;
        if (rt.role == TrackRole::GroundTruth && firstTruth < 0)
            firstTruth = m_bsTrack->count() - 1;
    }
    const auto choose = [](QComboBox *box, const QString &previous, int byRole) {
        const int kept = box->findText(previous);
        box->setCurrentIndex(kept >= 0 ? kept : (byRole >= 0 ? byRole : (box->count() ? 0 : -1)));
    };
    choose(m_auTrack, au, firstAu);
    choose(m_bsTrack, bs, firstTruth);
    rebuildPairChoices();
}

void LagPanel::rebuildPairChoices()
{
    const QString previous = m_pair->currentText();
    m_pair->clear();
    m_auGraph->data()->clear();  // other data: fit the axes again
    m_bsGraph->data()->clear();
    const int au = auTrackIndex(), bs = blendShapeTrackIndex();
    if (au >= 0 && bs >= 0) {
        const Track &a = *m_session.track(au).track, &b = *m_session.track(bs).track;
        for (const align::ChannelPair &p : align::knownChannelPairs())
            if (a.channelIndex(p.reference) >= 0 && b.channelIndex(p.target) >= 0)
                m_pair->addItem(tr("%1 / %2").arg(p.reference, p.target), QStringList{p.reference, p.target});
    }
    m_pair->setCurrentIndex(std::max(m_pair->findText(previous), m_pair->count() ? 0 : -1));
    if (au >= 0 && bs >= 0 && m_pair->count() == 0)
        showMessage(tr("The chosen tracks have none of the channel pairs (e.g. AU26_r in the AU track and "
                       "jawOpen in the blend-shape track)."),
                    true);
    else
        showMessage({}, false);
    clearEstimate();
    refreshOverlay();
    refreshOffsetBox();
}

void LagPanel::refreshOverlay()
{
    const int au = auTrackIndex(), bs = blendShapeTrackIndex();
    const QStringList pair = m_pair->currentData().toStringList();
    if (au < 0 || bs < 0 || pair.size() != 2) {
        m_auGraph->data()->clear();
        m_bsGraph->data()->clear();
        m_auGraph->setName(QString());
        m_bsGraph->setName(QString());
        m_overlay->replot(QCustomPlot::rpQueuedReplot);
        return;
    }
    const bool firstData = m_auGraph->data()->isEmpty() && m_bsGraph->data()->isEmpty();
    setChannelData(m_auGraph, m_session.track(au), pair[0]);
    setChannelData(m_bsGraph, m_session.track(bs), pair[1]);
    m_auGraph->setPen(QPen(trackColour(m_session, au), 1.5));
    m_bsGraph->setPen(QPen(trackColour(m_session, bs), 1.5));
    m_auGraph->setName(tr("%1 / 5 (%2)").arg(pair[0], m_session.track(au).name));
    m_bsGraph->setName(tr("%1 (%2), drag to shift").arg(pair[1], m_session.track(bs).name));
    if (firstData) {
        // The first ten seconds: enough to see the shapes line up, not so much they blur; the
        // value axis fitted to both so small movements are visible too.
        const double start = std::min(m_session.track(au).startOnClock(), m_session.track(bs).startOnClock());
        m_overlay->xAxis->setRange(start, start + 10.0);
        double low = 0.0, high = 0.05;
        for (QCPGraph *g : {m_auGraph, m_bsGraph}) {
            bool found = false;
            const QCPRange r = g->getValueRange(found);
            if (found) {
                low = std::min(low, r.lower);
                high = std::max(high, r.upper);
            }
        }
        m_overlay->yAxis->setRange(low - 0.05 * high, 1.1 * high);
    }
    m_overlay->replot(QCustomPlot::rpQueuedReplot);
}

void LagPanel::refreshOffsetBox()
{
    const int bs = blendShapeTrackIndex();
    m_offset->setEnabled(bs >= 0);
    if (bs < 0 || m_offset->hasFocus())
        return;  // never overwrite what the user is typing
    const QSignalBlocker block(m_offset);
    m_offset->setValue(m_session.track(bs).offsetSeconds);
}

void LagPanel::clearEstimate()
{
    m_estimate.reset();
    m_result->setText(tr("No estimate yet: press Estimate (Ctrl+E)."));
    refreshLagPlot();
}

bool LagPanel::estimate()
{
    const int au = auTrackIndex(), bs = blendShapeTrackIndex();
    const QStringList pair = m_pair->currentData().toStringList();
    if (au < 0 || bs < 0 || pair.size() != 2) {
        showMessage(tr("Choose an AU track, a blend-shape track and a channel pair first."), true);
        return false;
    }
    std::optional<align::LagOptions> options = align::presetByName(m_method->currentData().toString());
    if (!options) {
        showMessage(tr("Unknown method %1.").arg(m_method->currentText()), true);
        return false;
    }
    options->pairs = {{pair[0], pair[1]}};
    try {
        m_estimate = align::estimateLag(*m_session.track(au).track, *m_session.track(bs).track, *options);
    } catch (const std::exception &e) {
        // FileError names the track's file and what is missing; invalid_argument a too-short signal.
        m_estimate.reset();
        refreshLagPlot();
        showMessage(tr("Could not estimate the lag: %1").arg(QString::fromUtf8(e.what())), true);
        return false;
    }
    const align::LagEstimate &e = *m_estimate;
    const double target = e.offsetForTarget(m_session.track(au).offsetSeconds);
    m_result->setText(tr("max lag %1 frames at %2 Hz (refined %3) · delay %4 s · offset %5 s · "
                         "peak NCC %6 · peak ratio %7")
                          .arg(e.maxLag)
                          .arg(e.lagRateHz, 0, 'f', 3)
                          .arg(e.lagSamples, 0, 'f', 2)
                          .arg(formatSeconds(e.delaySeconds), formatSeconds(target))
                          .arg(e.peakNcc, 0, 'f', 3)
                          .arg(std::isfinite(e.peakRatio) ? QString::number(e.peakRatio, 'f', 2) : tr("no other peak")));
    showMessage({}, false);
    refreshLagPlot();
    return true;
}

void LagPanel::refreshLagPlot()
{
    m_peakLine->setVisible(m_estimate.has_value());
    m_peakLabel->setVisible(m_estimate.has_value());
    if (!m_estimate) {
        m_curveGraph->data()->clear();
        m_peakGraph->data()->clear();
        m_lagPlot->xAxis->setLabel(tr("lag (frames)"));
        m_lagPlot->replot(QCustomPlot::rpQueuedReplot);
        return;
    }
    const align::LagCurve &curve = m_estimate->curve;
    QVector<double> x, y;
    x.reserve(int(curve.values.size()));
    y.reserve(int(curve.values.size()));
    for (size_t i = 0; i < curve.values.size(); ++i) {
        x.push_back(curve.firstLag + double(i));
        y.push_back(curve.values[i]);  // NaN outside the search window: a gap
    }
    m_curveGraph->setData(x, y, true);
    const size_t peak = size_t(m_estimate->maxLag - curve.firstLag);
    const double peakValue = peak < curve.values.size() ? curve.values[peak] : qQNaN();
    m_peakGraph->setData({double(m_estimate->maxLag)}, {peakValue}, true);
    m_peakLine->point1->setCoords(m_estimate->lagSamples, 0);
    m_peakLine->point2->setCoords(m_estimate->lagSamples, 1);
    m_peakLabel->setText(tr("peak at %1 frames").arg(m_estimate->lagSamples, 0, 'f', 2));
    m_lagPlot->xAxis->setLabel(tr("lag (frames at %1 Hz; %2)").arg(curve.rateHz, 0, 'f', 2).arg(m_estimate->method));
    m_lagPlot->rescaleAxes();
    m_lagPlot->replot(QCustomPlot::rpQueuedReplot);
}

bool LagPanel::apply()
{
    if (!m_estimate) {
        showMessage(tr("Nothing to apply: estimate the lag first."), true);
        return false;
    }
    const int au = auTrackIndex();
    return au >= 0 && setBlendShapeOffset(m_estimate->offsetForTarget(m_session.track(au).offsetSeconds), false);
}

bool LagPanel::nudge(double seconds)
{
    const int bs = blendShapeTrackIndex();
    if (bs < 0) {
        showMessage(tr("Choose a blend-shape track first."), true);
        return false;
    }
    return setBlendShapeOffset(m_session.track(bs).offsetSeconds + seconds, false);
}

bool LagPanel::nudgeFrames(int frames)
{
    const int bs = blendShapeTrackIndex();
    if (bs < 0) {
        showMessage(tr("Choose a blend-shape track first."), true);
        return false;
    }
    return nudge(frames / m_session.track(bs).track->frameRate());
}

bool LagPanel::setBlendShapeOffset(double seconds, bool mergeWithPrevious)
{
    QString why;
    if (!m_session.setTrackOffset(blendShapeTrackIndex(), seconds, &why,
                                  mergeWithPrevious ? Session::Merge::WithPrevious : Session::Merge::Separate)) {
        showMessage(why, true);
        refreshOffsetBox();
        return false;
    }
    return true;
}

void LagPanel::showMessage(const QString &text, bool error)
{
    m_message->setText(text);
    m_message->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
    m_message->setVisible(!text.isEmpty());
}

void LagPanel::onOverlayPress(QMouseEvent *event)
{
    // Only a press on (a few pixels from) the blend-shape curve starts a drag of its track; a
    // press elsewhere pans the view as in the curves panel.
    const int bs = blendShapeTrackIndex();
    if (event->button() != Qt::LeftButton || bs < 0 || m_bsGraph->data()->isEmpty())
        return;
    const double distance = m_bsGraph->selectTest(event->position(), false);
    if (distance < 0 || distance > 6.0)
        return;
    m_dragging = true;
    m_dragMoved = false;
    m_dragStartX = m_overlay->xAxis->pixelToCoord(event->position().x());
    m_dragStartOffset = m_session.track(bs).offsetSeconds;
    m_overlay->setInteraction(QCP::iRangeDrag, false);
    m_overlay->setCursor(Qt::SizeHorCursor);
}

void LagPanel::onOverlayMove(QMouseEvent *event)
{
    if (!m_dragging)
        return;
    const double dx = m_overlay->xAxis->pixelToCoord(event->position().x()) - m_dragStartX;
    // The first step is its own undo step; the rest merge into it: one drag, one undo.
    if (setBlendShapeOffset(m_dragStartOffset + dx, m_dragMoved))
        m_dragMoved = true;
}

void LagPanel::onOverlayRelease(QMouseEvent *)
{
    if (!m_dragging)
        return;
    m_dragging = false;
    m_overlay->setInteraction(QCP::iRangeDrag, true);
    m_overlay->unsetCursor();
}

}  // namespace aubs
