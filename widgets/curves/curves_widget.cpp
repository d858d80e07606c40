#include "widgets/curves/curves_widget.h"

#include "core/metrics/alignment.h"
#include "core/model/vocabulary.h"
#include "widgets/curves/channel_mime.h"
#include "widgets/curves/column_graph.h"
#include "widgets/curves/span_readout.h"
#include "widgets/session/session.h"
#include "widgets/session/track_style.h"

#include <QContextMenuEvent>
#include <QJsonArray>
#include <QLabel>
#include <QMenu>
#include <QVBoxLayout>
#include <cmath>
#include <limits>
#include <qcustomplot.h>

namespace aubs {

namespace {

constexpr const char *kSettingsKey = "curves";

// The natural value range of a channel, or an empty range for "fit the data".
QCPRange valueRangeOf(const QString &channel)
{
    if (vocab::isArkitBlendShape(channel) || channel.endsWith(QLatin1String("_c")))
        return {-0.05, 1.05};
    if (channel.startsWith(QLatin1String("AU")) && channel.endsWith(QLatin1String("_r")))
        return {-0.1, 5.1};
    return {0.0, 0.0};
}

// Two channels share an axis when their natural ranges are the same.
bool sameScale(const QString &a, const QString &b)
{
    const QCPRange ra = valueRangeOf(a), rb = valueRangeOf(b);
    return ra.lower == rb.lower && ra.upper == rb.upper;
}

int columnsFor(int plots)
{
    if (plots <= 4)
        return 1;
    if (plots <= 12)
        return 2;
    return plots <= 30 ? 3 : 4;
}

QStringList defaultChannels(const Session &session)
{
    QStringList out;
    for (const char *c : {"jawOpen", "mouthSmileLeft", "eyeBlinkLeft", "browInnerUp"})
        for (const auto &t : session.recording().tracks)
            if (t.track && t.track->channelIndex(QLatin1String(c)) >= 0) {
                out << QLatin1String(c);
                break;
            }
    if (out.isEmpty())
        for (const auto &t : session.recording().tracks)
            if (t.track && t.track->channelCount() > 0)
                return t.track->channelNames().mid(0, 4);
    return out;
}

}  // namespace

CurvesWidget::CurvesWidget(Session &session, QWidget *parent)
    : QWidget(parent), m_session(session), m_plot(new QCustomPlot(this)), m_legend(new QLabel(this)), m_readout(new QLabel(this))
{
    setAcceptDrops(true);
    m_plot->setAcceptDrops(false);  // drops reach this widget
    // Speed: no antialiasing anywhere (the notes measured it as the largest cost), cached tick
    // labels, and curves drawn by ColumnGraph one pixel column at a time (see column_graph.h).
    m_plot->setNotAntialiasedElements(QCP::aeAll);
    m_plot->setPlottingHints(QCP::phCacheLabels);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    m_plot->plotLayout()->clear();
    m_plot->addLayer(QStringLiteral("cursor"), m_plot->layer(QStringLiteral("main")), QCustomPlot::limAbove);
    m_cursorLayer = m_plot->layer(QStringLiteral("cursor"));
    m_cursorLayer->setMode(QCPLayer::lmBuffered);

    m_legend->setTextFormat(Qt::RichText);
    m_legend->setContentsMargins(6, 2, 6, 2);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_legend);
    layout->addWidget(m_plot, 1);
    m_readout->setTextFormat(Qt::RichText);
    m_readout->setContentsMargins(6, 2, 6, 2);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->hide();
    layout->addWidget(m_readout);

    connect(m_plot, &QCustomPlot::mousePress, this, [this](QMouseEvent *e) { m_pressPos = e->position(); });
    connect(m_plot, &QCustomPlot::mouseRelease, this, [this](QMouseEvent *e) {
        if ((e->position() - m_pressPos).manhattanLength() > 4 || e->button() != Qt::LeftButton)
            return;
        const int i = panelAt(e->position());
        if (i < 0)
            return;
        const double t = m_panels[size_t(i)].rect->axis(QCPAxis::atBottom)->pixelToCoord(e->position().x());
        if (e->modifiers() & Qt::ShiftModifier)
            setCursorA(t);
        else if (e->modifiers() & Qt::ControlModifier)
            setCursorB(t);
        else
            m_session.clock()->setTime(t);
    });
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent *) {
        setTimeRange(m_session.clock()->rangeStart(), m_session.clock()->rangeEnd());
    });

    connect(&session, &Session::shownChannelsChanged, this, &CurvesWidget::rebuild);
    connect(&session, &Session::tracksChanged, this, [this] {
        // The first tracks of a recording show a few common channels rather than nothing.
        if (m_session.shownChannels().isEmpty())
            m_session.setShownChannels(defaultChannels(m_session));
        rebuild();
    });
    connect(&session, &Session::trackChanged, this, &CurvesWidget::rebuild);
    connect(&session, &Session::trackOffsetChanged, this, &CurvesWidget::refreshOffsets);
    connect(&session, &Session::recordingReplaced, this, &CurvesWidget::restoreViewSettings);
    connect(session.clock(), &Clock::timeChanged, this, &CurvesWidget::moveCursor);
    if (m_session.shownChannels().isEmpty())
        m_session.setShownChannels(defaultChannels(m_session));
    rebuild();
}

int CurvesWidget::graphCount() const
{
    return m_plot->graphCount();
}

void CurvesWidget::restoreViewSettings()
{
    const QJsonObject s = m_session.viewSettings(QLatin1String(kSettingsKey));
    m_overlays.clear();
    const QJsonObject overlays = s.value("overlays").toObject();
    for (auto it = overlays.begin(); it != overlays.end(); ++it)
        for (const auto &v : it.value().toArray())
            m_overlays[it.key()] << v.toString();
    m_shadeError = s.value("shade_error").toBool(true);
    QStringList channels;
    for (const auto &v : s.value("channels").toArray())
        channels << v.toString();
    if (channels.isEmpty())
        channels = defaultChannels(m_session);
    if (channels == m_session.shownChannels())
        rebuild();
    else
        m_session.setShownChannels(channels);  // rebuilds through shownChannelsChanged
    const QJsonArray x = s.value("time_range").toArray();
    if (x.size() == 2 && x[1].toDouble() > x[0].toDouble())
        setTimeRange(x[0].toDouble(), x[1].toDouble());
}

void CurvesWidget::saveViewSettings()
{
    QJsonObject overlays;
    for (auto it = m_overlays.begin(); it != m_overlays.end(); ++it)
        if (!it.value().isEmpty())
            overlays.insert(it.key(), QJsonArray::fromStringList(it.value()));
    QJsonObject s;
    s.insert("channels", QJsonArray::fromStringList(m_session.shownChannels()));
    s.insert("overlays", overlays);
    s.insert("shade_error", m_shadeError);
    if (!m_panels.empty())
        s.insert("time_range", QJsonArray{visibleFrom(), visibleTo()});
    m_session.setViewSettings(QLatin1String(kSettingsKey), s);
}

void CurvesWidget::rebuild()
{
    const bool hadPanels = !m_panels.empty();
    const double from = hadPanels ? visibleFrom() : m_session.clock()->rangeStart();
    const double to = hadPanels ? visibleTo() : m_session.clock()->rangeEnd();

    m_plot->clearItems();
    m_plot->clearGraphs();
    m_plot->plotLayout()->clear();
    m_panels.clear();

    const QStringList channels = m_session.shownChannels();
    const int columns = columnsFor(int(channels.size()));
    const int rows = (int(channels.size()) + columns - 1) / std::max(1, columns);
    auto *group = new QCPMarginGroup(m_plot);
    const bool small = channels.size() > 4;
    QFont tickFont = font();
    tickFont.setPointSizeF(font().pointSizeF() * (small ? 0.75 : 0.9));

    for (int i = 0; i < channels.size(); ++i) {
        Panel panel;
        panel.channel = channels[i];
        panel.overlays = m_overlays.value(panel.channel);
        panel.rect = new QCPAxisRect(m_plot);
        m_plot->plotLayout()->addElement(i % rows, i / rows, panel.rect);
        panel.rect->setMarginGroup(QCP::msLeft | QCP::msRight, group);
        panel.rect->setRangeDrag(Qt::Horizontal);
        panel.rect->setRangeZoom(Qt::Horizontal);
        if (small) {
            panel.rect->setAutoMargins(QCP::msLeft | QCP::msRight | QCP::msBottom);
            panel.rect->setMargins(QMargins(0, 2, 0, 0));
        }
        QCPAxis *x = panel.rect->axis(QCPAxis::atBottom);
        QCPAxis *y = panel.rect->axis(QCPAxis::atLeft);
        x->setTickLabelFont(tickFont);
        y->setTickLabelFont(tickFont);
        x->setTickLabels(!small || i % rows == rows - 1 || i == channels.size() - 1);
        if (small)
            y->ticker()->setTickCount(2);
        x->setRange(from, to);
        const QCPRange yr = valueRangeOf(panel.channel);
        if (yr.upper > yr.lower)
            y->setRange(yr);
        connect(x, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), this,
                [this, rect = panel.rect](const QCPRange &) { syncTimeAxes(rect); });

        auto *title = new QCPItemText(m_plot);
        title->setClipToAxisRect(false);
        title->position->setType(QCPItemPosition::ptAxisRectRatio);
        title->position->setAxisRect(panel.rect);
        title->position->setCoords(0.01, 0.02);
        title->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
        title->setFont(tickFont);
        title->setText(panel.overlays.isEmpty() ? panel.channel
                                                : panel.channel + QStringLiteral(" + ") + panel.overlays.join(QStringLiteral(", ")));

        addGraphs(panel, panel.channel, false);
        for (const QString &o : panel.overlays)
            addGraphs(panel, o, !sameScale(panel.channel, o));
        if (m_differences.contains(panel.channel))
            addDifferenceGraphs(panel);
        if (yr.upper <= yr.lower)
            y->rescale();

        panel.cursor = new QCPItemStraightLine(m_plot);
        panel.cursor->setLayer(m_cursorLayer);
        panel.cursor->setClipAxisRect(panel.rect);
        panel.cursor->point1->setAxes(x, y);
        panel.cursor->point2->setAxes(x, y);
        panel.cursor->setPen(QPen(QColor(220, 30, 30), 1.5));
        for (QCPItemStraightLine **line : {&panel.cursorA, &panel.cursorB}) {
            *line = new QCPItemStraightLine(m_plot);
            (*line)->setLayer(m_cursorLayer);
            (*line)->setClipAxisRect(panel.rect);
            (*line)->point1->setAxes(x, y);
            (*line)->point2->setAxes(x, y);
            (*line)->setPen(QPen(line == &panel.cursorA ? QColor(0, 114, 178) : QColor(213, 94, 0), 1.5, Qt::DashLine));
        }
        m_panels.push_back(std::move(panel));
    }
    applyShading();
    updateLegend();
    saveViewSettings();
    updateSpanCursors();
    moveCursor(m_session.clock()->time());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void CurvesWidget::addGraphs(Panel &panel, const QString &channel, bool rightAxis)
{
    QCPAxis *x = panel.rect->axis(QCPAxis::atBottom);
    QCPAxis *y = panel.rect->axis(rightAxis ? QCPAxis::atRight : QCPAxis::atLeft);
    if (rightAxis) {
        y->setVisible(true);
        y->setTickLabelFont(panel.rect->axis(QCPAxis::atLeft)->tickLabelFont());
        const QCPRange r = valueRangeOf(channel);
        if (r.upper > r.lower)
            y->setRange(r);
    }
    for (int t = 0; t < m_session.trackCount(); ++t) {
        const RecordingTrack &rt = m_session.track(t);
        if (!rt.track || rt.track->channelIndex(channel) < 0)
            continue;
        auto *g = new ColumnGraph(x, y);  // registers itself with the plot
        QPen pen(trackColour(m_session, t));
        pen.setWidthF(rt.role == TrackRole::GroundTruth ? 1.6 : 1.2);
        if (rightAxis)
            pen.setStyle(Qt::DashLine);
        g->setPen(pen);
        g->setName(rt.name);
        g->setProperty("channel", channel);
        fillGraphData(g, t, channel);
        panel.graphs.emplace_back(t, g);
    }
    if (rightAxis && valueRangeOf(channel).upper <= valueRangeOf(channel).lower)
        y->rescale();
}

void CurvesWidget::fillGraphData(QCPGraph *graph, int trackIndex, const QString &channel)
{
    const RecordingTrack &rt = m_session.track(trackIndex);
    const Track &track = *rt.track;
    const int c = track.channelIndex(channel);
    const float *values = track.channelData(c);
    QVector<QCPGraphData> data(track.sampleCount());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < track.sampleCount(); ++i) {
        data[i].key = track.timeAt(i) + rt.offsetSeconds;
        data[i].value = track.isValid(i) ? double(values[i]) : nan;
    }
    graph->data()->set(data, true);
}

void CurvesWidget::applyShading()
{
    for (Panel &panel : m_panels) {
        ColumnGraph *truth = nullptr;
        for (auto [t, g] : panel.graphs)
            if (m_session.track(t).role == TrackRole::GroundTruth && g->property("channel") == panel.channel) {
                truth = g;
                break;
            }
        for (auto [t, g] : panel.graphs) {
            const bool shade = m_shadeError && truth && g != truth && m_session.track(t).role == TrackRole::Prediction
                               && g->property("channel") == panel.channel;
            QColor fill = trackColour(m_session, t);
            fill.setAlpha(55);
            g->setErrorBand(shade ? truth : nullptr, fill);
        }
    }
}

void CurvesWidget::setShadeError(bool on)
{
    if (on == m_shadeError)
        return;
    m_shadeError = on;
    applyShading();
    saveViewSettings();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void CurvesWidget::refreshOffsets(int trackIndex)
{
    if (!m_differences.isEmpty()) {
        rebuild();  // differences depend on every offset: align again
        return;
    }
    for (Panel &panel : m_panels)
        for (auto [t, g] : panel.graphs)
            if (t == trackIndex)
                fillGraphData(g, t, g->property("channel").toString());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void CurvesWidget::moveCursor(double seconds)
{
    if (m_panels.empty())
        return;
    // While playing, page the view forward when the cursor leaves it.
    const double from = visibleFrom(), to = visibleTo();
    if (m_session.clock()->isPlaying() && (seconds > to || seconds < from)) {
        const double w = to - from;
        setTimeRange(seconds - 0.05 * w, seconds + 0.95 * w);
    }
    for (Panel &p : m_panels) {
        p.cursor->point1->setCoords(seconds, 0.0);
        p.cursor->point2->setCoords(seconds, 1.0);
    }
    m_cursorLayer->replot();
}

// Prediction minus ground truth on the ground truth's clock: core/metrics' time-mode alignment
// interpolates the prediction at the ground truth's samples (offsets applied), as the metrics do.
void CurvesWidget::addDifferenceGraphs(Panel &panel)
{
    int gtIndex = -1;
    for (int t = 0; t < m_session.trackCount() && gtIndex < 0; ++t)
        if (m_session.track(t).role == TrackRole::GroundTruth)
            gtIndex = t;
    if (gtIndex < 0)
        return;
    const RecordingTrack &gt = m_session.track(gtIndex);
    if (!gt.track || gt.track->channelIndex(panel.channel) < 0)
        return;
    QCPAxis *x = panel.rect->axis(QCPAxis::atBottom), *y = panel.rect->axis(QCPAxis::atLeft);
    for (int t = 0; t < m_session.trackCount(); ++t) {
        const RecordingTrack &rt = m_session.track(t);
        if (rt.role != TrackRole::Prediction || !rt.track || rt.track->channelIndex(panel.channel) < 0)
            continue;
        metrics::AlignOptions o;
        o.mode = metrics::CompareMode::Time;
        o.predictionOffset = rt.offsetSeconds - gt.offsetSeconds;
        o.channels = {panel.channel};
        metrics::AlignedPair a;
        try {
            a = metrics::align(*gt.track, *rt.track, o);
        } catch (const std::invalid_argument &) {
            continue;  // no common channel after all
        }
        QVector<QCPGraphData> data(a.frames());
        for (int i = 0; i < a.frames(); ++i)
            data[i] = {a.times[size_t(i)] + gt.offsetSeconds, a.prediction(i, 0) - a.groundTruth(i, 0)};
        auto *g = new ColumnGraph(x, y);
        QPen pen(trackColour(m_session, t));
        pen.setWidthF(1.0);
        pen.setStyle(Qt::DotLine);
        g->setPen(pen);
        g->setName(tr("%1 − ground truth").arg(rt.name));
        g->setProperty("channel", QStringLiteral("difference"));
        g->data()->set(data, true);
        panel.graphs.emplace_back(t, g);
    }
    y->setRange(-1.05, 1.05);  // a difference of weights in [0, 1] lies in [-1, 1]
}

void CurvesWidget::showDifference(const QString &channel, bool on)
{
    if (on == m_differences.contains(channel))
        return;
    if (on)
        m_differences.insert(channel);
    else
        m_differences.remove(channel);
    rebuild();
}

void CurvesWidget::setCursorA(double seconds)
{
    m_cursorA = seconds;
    updateSpanCursors();
}

void CurvesWidget::setCursorB(double seconds)
{
    m_cursorB = seconds;
    updateSpanCursors();
}

void CurvesWidget::clearSpanCursors()
{
    m_cursorA.reset();
    m_cursorB.reset();
    updateSpanCursors();
}

QString CurvesWidget::spanReadout() const
{
    return m_readout->isVisible() || (m_cursorA && m_cursorB) ? m_readout->text() : QString();
}

void CurvesWidget::updateSpanCursors()
{
    for (Panel &p : m_panels)
        for (auto [line, at] : {std::pair{p.cursorA, m_cursorA}, std::pair{p.cursorB, m_cursorB}}) {
            line->setVisible(at.has_value());
            if (at) {
                line->point1->setCoords(*at, 0.0);
                line->point2->setCoords(*at, 1.0);
            }
        }
    const bool both = m_cursorA && m_cursorB;
    m_readout->setText(both ? SpanReadout::html(m_session, *m_cursorA, *m_cursorB, m_session.shownChannels()) : QString());
    m_readout->setVisible(both);
    m_cursorLayer->replot();
}

void CurvesWidget::syncTimeAxes(const QCPAxisRect *source)
{
    if (m_syncing)
        return;
    m_syncing = true;
    const QCPRange r = source->axis(QCPAxis::atBottom)->range();
    for (Panel &p : m_panels)
        if (p.rect != source)
            p.rect->axis(QCPAxis::atBottom)->setRange(r);
    m_syncing = false;
    saveViewSettings();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void CurvesWidget::setTimeRange(double from, double to)
{
    if (m_panels.empty() || !(to > from))
        return;
    m_panels.front().rect->axis(QCPAxis::atBottom)->setRange(from, to);  // syncs the others
}

double CurvesWidget::visibleFrom() const
{
    return m_panels.empty() ? 0.0 : m_panels.front().rect->axis(QCPAxis::atBottom)->range().lower;
}

double CurvesWidget::visibleTo() const
{
    return m_panels.empty() ? 0.0 : m_panels.front().rect->axis(QCPAxis::atBottom)->range().upper;
}

void CurvesWidget::updateLegend()
{
    QStringList entries;
    for (int t = 0; t < m_session.trackCount(); ++t) {
        const RecordingTrack &rt = m_session.track(t);
        if (!rt.track || rt.track->isEmpty())
            continue;
        entries << QStringLiteral("<span style=\"color:%1\">&#9632;</span>&nbsp;%2 <small>(%3)</small>")
                       .arg(trackColour(m_session, t).name(), rt.name.toHtmlEscaped(), roleLabel(rt.role));
    }
    const bool comparable = m_session.recording().firstOfRole(TrackRole::GroundTruth)
                            && m_session.recording().firstOfRole(TrackRole::Prediction);
    if (m_shadeError && comparable)
        entries << tr("<small>shaded: error against ground truth</small>");
    m_legend->setText(entries.join(QStringLiteral("&nbsp;&nbsp;&nbsp;")));
    m_legend->setVisible(!entries.isEmpty());
}

int CurvesWidget::panelAt(const QPointF &pos) const
{
    for (size_t i = 0; i < m_panels.size(); ++i)
        if (m_panels[i].rect->rect().contains(pos.toPoint()))
            return int(i);
    return -1;
}

void CurvesWidget::overlay(const QString &onChannel, const QString &channel)
{
    if (onChannel == channel || m_overlays.value(onChannel).contains(channel))
        return;
    m_overlays[onChannel] << channel;
    rebuild();
}

void CurvesWidget::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasFormat(QLatin1String(kChannelMimeType)))
        event->acceptProposedAction();
    else
        event->ignore();  // files go on to the main window
}

void CurvesWidget::dropEvent(QDropEvent *event)
{
    const QStringList channels = channelsFromMime(event->mimeData());
    if (channels.isEmpty())
        return event->ignore();
    const int i = panelAt(m_plot->mapFrom(this, event->position().toPoint()));
    if (i >= 0) {
        for (const QString &c : channels)
            overlay(m_panels[size_t(i)].channel, c);
    } else {
        QStringList shown = m_session.shownChannels();
        for (const QString &c : channels)
            if (!shown.contains(c))
                shown << c;
        m_session.setShownChannels(shown);
    }
    event->acceptProposedAction();
}

void CurvesWidget::contextMenuEvent(QContextMenuEvent *event)
{
    QMenu menu(this);
    QAction *shade = menu.addAction(tr("Shade the error against ground truth"));
    shade->setCheckable(true);
    shade->setChecked(m_shadeError);
    connect(shade, &QAction::toggled, this, &CurvesWidget::setShadeError);
    menu.addAction(tr("Fit the whole recording"), this, [this] {
        setTimeRange(m_session.clock()->rangeStart(), m_session.clock()->rangeEnd());
    });
    const int i = panelAt(m_plot->mapFrom(this, event->pos()));
    if (i >= 0 && !m_panels[size_t(i)].overlays.isEmpty()) {
        const QString channel = m_panels[size_t(i)].channel;
        menu.addAction(tr("Remove overlays from %1").arg(channel), this, [this, channel] {
            m_overlays.remove(channel);
            rebuild();
        });
    }
    if (i >= 0) {
        const double t = m_panels[size_t(i)].rect->axis(QCPAxis::atBottom)->pixelToCoord(m_plot->mapFrom(this, event->pos()).x());
        menu.addSeparator();
        menu.addAction(tr("Set cursor A here (Shift+click)"), this, [this, t] { setCursorA(t); });
        menu.addAction(tr("Set cursor B here (Ctrl+click)"), this, [this, t] { setCursorB(t); });
        if (m_cursorA || m_cursorB)
            menu.addAction(tr("Clear the A/B cursors"), this, &CurvesWidget::clearSpanCursors);
        const QString channel = m_panels[size_t(i)].channel;
        QAction *difference = menu.addAction(tr("Show prediction − ground truth on %1").arg(channel));
        difference->setCheckable(true);
        difference->setChecked(m_differences.contains(channel));
        connect(difference, &QAction::toggled, this, [this, channel](bool on) { showDifference(channel, on); });
        menu.addSeparator();
        menu.addAction(tr("Hide %1").arg(channel), this, [this, channel] {
            QStringList shown = m_session.shownChannels();
            shown.removeAll(channel);
            m_session.setShownChannels(shown);
        });
    }
    menu.exec(event->globalPos());
}

}  // namespace aubs
