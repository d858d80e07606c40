#include "widgets/timeline/timeline_view.h"

#include "widgets/timeline/clock_axis.h"
#include "core/io/file_error.h"
#include "core/project/project.h"
#include "widgets/session/session.h"
#include "widgets/session/track_style.h"

#include <QContextMenuEvent>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <cmath>

namespace aubs {

namespace {
constexpr int kGutter = ClockAxis::kGutter;  // track names
constexpr int kRuler = 24;
constexpr int kRow = 22;
constexpr int kMargin = ClockAxis::kMargin;

// A "nice" tick step (1, 2 or 5 x 10^k seconds) giving about one tick per minPixels.
double tickStep(double secondsPerPixel, double minPixels)
{
    const double raw = secondsPerPixel * minPixels;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw)
            return m * magnitude;
    return 10.0 * magnitude;
}
}  // namespace

TimelineView::TimelineView(Session &session, QWidget *parent) : QWidget(parent), m_session(session)
{
    setMouseTracking(false);
    setFocusPolicy(Qt::NoFocus);  // playback keys belong to the window
    setToolTip(tr("Drag to scrub. Shift+drag on the ruler: loop range. Ctrl+drag a track: shift it in time. "
                  "Right-click a track for its offset, rate and file."));
    auto refresh = [this] { updateGeometry(); update(); };
    connect(&session, &Session::tracksChanged, this, refresh);
    connect(&session, &Session::recordingReplaced, this, refresh);
    connect(&session, &Session::trackChanged, this, refresh);
    connect(&session, &Session::trackOffsetChanged, this, refresh);
    connect(&session, &Session::selectedTrackChanged, this, refresh);
    connect(session.clock(), &Clock::timeChanged, this, qOverload<>(&QWidget::update));
    connect(session.clock(), &Clock::loopChanged, this, qOverload<>(&QWidget::update));
    connect(session.clock(), &Clock::rangeChanged, this, qOverload<>(&QWidget::update));
}

QSize TimelineView::sizeHint() const
{
    return {800, kRuler + kRow * std::max(3, m_session.trackCount()) + 4};
}

QSize TimelineView::minimumSizeHint() const
{
    return {300, kRuler + kRow * std::max(1, m_session.trackCount()) + 4};
}

double TimelineView::xOf(double seconds) const { return ClockAxis::of(*m_session.clock(), width()).xOf(seconds); }

double TimelineView::timeAtX(double x) const { return ClockAxis::of(*m_session.clock(), width()).timeAtX(x); }

QRect TimelineView::rowRect(int trackIndex) const
{
    return {0, kRuler + trackIndex * kRow, width(), kRow};
}

int TimelineView::trackAt(QPoint p) const
{
    if (p.y() < kRuler)
        return -1;
    const int i = (p.y() - kRuler) / kRow;
    return i < m_session.trackCount() ? i : -1;
}

void TimelineView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    const Clock &c = *m_session.clock();
    if (c.hasLoop()) {
        const QRectF loop(QPointF(xOf(c.loopStart()), 0), QPointF(xOf(c.loopEnd()), height()));
        p.fillRect(loop, QColor(70, 130, 220, 40));
    }
    paintRuler(p);
    for (int i = 0; i < m_session.trackCount(); ++i)
        paintTrack(p, i);
    if (m_session.trackCount() == 0) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect().adjusted(kGutter, kRuler, 0, 0), Qt::AlignCenter,
                   tr("Drop face videos, OpenFace or Live Link Face files here"));
    }
    const double x = xOf(c.time());
    p.setPen(QPen(QColor(220, 30, 30), 2));
    p.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void TimelineView::paintRuler(QPainter &p)
{
    const Clock &c = *m_session.clock();
    p.fillRect(QRect(0, 0, width(), kRuler), palette().alternateBase());
    const double secondsPerPixel = (c.rangeEnd() - c.rangeStart()) / std::max(1, width() - kGutter - kMargin);
    if (!(secondsPerPixel > 0))
        return;
    const double step = tickStep(secondsPerPixel, 70);
    p.setPen(palette().color(QPalette::Text));
    for (double t = std::ceil(c.rangeStart() / step) * step; t <= c.rangeEnd() + 1e-9; t += step) {
        const double x = xOf(t);
        p.drawLine(QPointF(x, kRuler - 6), QPointF(x, kRuler));
        p.drawText(QPointF(x + 3, kRuler - 8), QStringLiteral("%1 s").arg(t, 0, 'f', step < 1 ? 1 : 0));
    }
}

void TimelineView::paintTrack(QPainter &p, int index)
{
    const RecordingTrack &t = m_session.track(index);
    const QRect row = rowRect(index);
    const bool selected = index == m_session.selectedTrack();
    if (selected)
        p.fillRect(row, palette().highlight().color().lighter(170));
    const QColor colour = trackColour(m_session, index);
    const bool missing = isMissing(t);
    p.fillRect(QRect(6, row.top() + 6, 10, 10), colour);
    p.setPen(missing ? QColor(200, 0, 0) : palette().color(QPalette::Text));
    const QString label = missing ? tr("%1 (missing)").arg(t.name) : t.name;
    p.drawText(QRect(22, row.top(), kGutter - 26, row.height()), Qt::AlignVCenter | Qt::AlignLeft,
               p.fontMetrics().elidedText(label, Qt::ElideMiddle, kGutter - 26));
    const double x0 = xOf(t.startOnClock());
    const double x1 = std::max(x0 + 2, xOf(t.endOnClock()));
    const QRectF bar(x0, row.top() + 4, x1 - x0, row.height() - 8);
    if (missing) {
        p.fillRect(bar, QBrush(QColor(200, 0, 0, 120), Qt::BDiagPattern));
    } else {
        QColor fill = colour;
        fill.setAlpha(150);
        p.fillRect(bar, fill);
        // Invalid samples (tracking lost) drawn as gaps, so a bad stretch is visible at a glance.
        if (t.track && t.track->invalidCount() > 0) {
            const double rate = t.track->frameRate();
            for (auto [a, b] : t.track->invalidSpans()) {
                const double xa = xOf(t.track->timeAt(a) + t.offsetSeconds);
                const double xb = xOf(t.track->timeAt(b) + 1.0 / rate + t.offsetSeconds);
                p.fillRect(QRectF(xa, bar.top(), std::max(1.0, xb - xa), bar.height()), QColor(255, 255, 255, 170));
            }
        }
    }
    if (t.offsetSeconds != 0.0) {
        p.setPen(palette().color(QPalette::Text));
        p.drawText(bar.adjusted(4, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft,
                   tr("%1%2 s").arg(t.offsetSeconds > 0 ? "+" : "").arg(t.offsetSeconds, 0, 'f', 3));
    }
}

void TimelineView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return;
    const QPoint pos = event->position().toPoint();
    const int track = trackAt(pos);
    const double t = timeAtX(pos.x());
    if (pos.x() < kGutter) {
        if (track >= 0)
            m_session.setSelectedTrack(track);
        return;
    }
    if (track >= 0 && (event->modifiers() & Qt::ControlModifier)) {
        m_drag = Drag::Offset;
        m_dragTrack = track;
        m_dragStartTime = t;
        m_dragStartOffset = m_session.track(track).offsetSeconds;
        m_dragEdited = false;
        m_session.clock()->pause();
        return;
    }
    if (pos.y() < kRuler && (event->modifiers() & Qt::ShiftModifier)) {
        m_drag = Drag::Loop;
        m_dragStartTime = t;
        m_session.clock()->setLoop(t, t);
        return;
    }
    m_drag = Drag::Scrub;
    m_session.clock()->setTime(t);
}

void TimelineView::mouseMoveEvent(QMouseEvent *event)
{
    const double t = timeAtX(event->position().x());
    switch (m_drag) {
    case Drag::Scrub: m_session.clock()->setTime(t); break;
    case Drag::Loop: m_session.clock()->setLoop(m_dragStartTime, t); break;
    case Drag::Offset: {
        // Snap to the selected track's frames so an offset is a whole number of frames by default.
        const double rate = m_session.frameRate();
        const double offset = m_dragStartOffset + std::round((t - m_dragStartTime) * rate) / rate;
        // The first edit of a drag is a new undo step; the following ones merge into it.
        if (offset != m_session.track(m_dragTrack).offsetSeconds) {
            m_session.setTrackOffset(m_dragTrack, offset, nullptr,
                                     m_dragEdited ? Session::Merge::WithPrevious : Session::Merge::Separate);
            m_dragEdited = true;
        }
        break;
    }
    case Drag::None: break;
    }
}

void TimelineView::mouseReleaseEvent(QMouseEvent *)
{
    if (m_drag == Drag::Loop && m_session.clock()->loopEnd() - m_session.clock()->loopStart() < 1e-3)
        m_session.clock()->clearLoop();
    m_drag = Drag::None;
}

void TimelineView::contextMenuEvent(QContextMenuEvent *event)
{
    const int index = trackAt(event->pos());
    if (index < 0)
        return;
    m_session.setSelectedTrack(index);
    QMenu menu(this);
    const bool missing = isMissing(m_session.track(index));
    if (missing)
        menu.addAction(tr("Locate file…"), this, [this, index] { locate(index); });
    menu.addAction(tr("Set offset…"), this, [this, index] { editOffset(index); });
    if (m_session.track(index).track && !missing)
        menu.addAction(tr("Set rate…"), this, [this, index] { editRate(index); });
    menu.addAction(tr("Rename…"), this, [this, index] { rename(index); });
    if (!missing)
        menu.addAction(tr("Replace file…"), this, [this, index] { locate(index); });
    menu.addSeparator();
    menu.addAction(tr("Remove track"), this, [this, index] { m_session.removeTrack(index); });
    menu.exec(event->globalPos());
}

void TimelineView::showError(const QString &message)
{
    QMessageBox::warning(this, tr("Cannot change the track"), message);
}

void TimelineView::editOffset(int index)
{
    bool ok = false;
    const double s = QInputDialog::getDouble(this, tr("Offset"),
                                             tr("Offset of \"%1\" on the clock (seconds; positive: later):")
                                                 .arg(m_session.track(index).name),
                                             m_session.track(index).offsetSeconds, -3600, 3600, 4, &ok);
    QString why;
    if (ok && !m_session.setTrackOffset(index, s, &why))
        showError(why);
}

void TimelineView::editRate(int index)
{
    bool ok = false;
    const double hz = QInputDialog::getDouble(this, tr("Rate"),
                                              tr("Sample rate of \"%1\" (Hz); samples are re-timed to i / rate:")
                                                  .arg(m_session.track(index).name),
                                              m_session.track(index).track->nominalRate(), 0.1, 1000, 3, &ok);
    QString why;
    if (ok && !m_session.setTrackRate(index, hz, &why))
        showError(why);
}

void TimelineView::rename(int index)
{
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Rename track"), tr("Name:"), QLineEdit::Normal,
                                               m_session.track(index).name, &ok);
    QString why;
    if (ok && !m_session.renameTrack(index, name, &why))
        showError(why);
}

void TimelineView::locate(int index)
{
    const QString old = trackPath(m_session.track(index));
    const QString path = QFileDialog::getOpenFileName(this, tr("Locate \"%1\"").arg(QFileInfo(old).fileName()),
                                                      QFileInfo(old).absolutePath());
    if (path.isEmpty())
        return;
    try {
        QString why;
        if (!m_session.replaceTrackData(index, readRecordingTrack(path), &why))
            showError(why);
    } catch (const FileError &e) {
        showError(e.toString());
    }
}

}  // namespace aubs
