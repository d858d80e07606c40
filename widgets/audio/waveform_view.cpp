#include "widgets/audio/waveform_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>

namespace aubs {

WaveformView::WaveformView(QWidget *parent) : QWidget(parent)
{
    setMinimumHeight(24);  // small: the dock under the curves must not make the window taller
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void WaveformView::setCache(std::shared_ptr<const audio::PeakCache> cache, double clockOffset)
{
    m_cache = std::move(cache);
    m_offset = clockOffset;
    if (m_cache)
        m_message.clear();
    update();
}

void WaveformView::setClockOffset(double seconds)
{
    m_offset = seconds;
    update();
}

void WaveformView::setMessage(const QString &text)
{
    m_message = text;
    update();
}

void WaveformView::setTimeRange(double from, double to)
{
    if (!(to > from) || (from == m_from && to == m_to))
        return;
    m_from = from;
    m_to = to;
    update();
}

void WaveformView::setCursorTime(double seconds)
{
    if (seconds == m_cursor)
        return;
    const int oldX = int(xAtTime(m_cursor));
    m_cursor = seconds;
    const int newX = int(xAtTime(m_cursor));
    update(QRect(std::min(oldX, newX) - 2, 0, std::abs(newX - oldX) + 5, height()));
}

void WaveformView::setMuted(bool muted)
{
    m_muted = muted;
    update();
}

double WaveformView::timeAtX(double x) const
{
    return m_from + x / std::max(1, width()) * (m_to - m_from);
}

double WaveformView::xAtTime(double t) const
{
    return (t - m_from) / (m_to - m_from) * width();
}

void WaveformView::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().color(QPalette::Base));
    const double mid = height() / 2.0;
    const double half = height() / 2.0 - 2.0;
    if (m_cache && m_cache->sampleCount() > 0) {
        const int columns = width();
        m_lo.resize(size_t(columns));
        m_hi.resize(size_t(columns));
        const double rate = m_cache->sampleRate();
        const double samplesPerColumn = (m_to - m_from) / columns * rate;
        m_cache->envelope((m_from - m_offset) * rate, samplesPerColumn, columns, m_lo.data(), m_hi.data());
        // One vertical line per column, at least one pixel tall so quiet passages stay visible.
        QVector<QLineF> lines;
        lines.reserve(columns);
        for (int c = 0; c < columns; ++c) {
            if (m_lo[size_t(c)] > m_hi[size_t(c)])
                continue;
            const double top = mid - m_hi[size_t(c)] * half;
            const double bottom = std::max(top + 1.0, mid - m_lo[size_t(c)] * half);
            lines.append(QLineF(c + 0.5, top, c + 0.5, bottom));
        }
        QColor wave = palette().color(QPalette::Highlight);
        if (m_muted)
            wave = palette().color(QPalette::Disabled, QPalette::Text);
        p.setPen(QPen(wave, 1.0));
        p.drawLines(lines);
        p.setPen(QPen(palette().color(QPalette::Mid), 1.0, Qt::DotLine));
        p.drawLine(QPointF(0, mid), QPointF(width(), mid));
    }
    if (!m_message.isEmpty()) {
        p.setPen(palette().color(QPalette::Text));
        p.drawText(rect().adjusted(8, 4, -8, -4), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, m_message);
    }
    p.setPen(QPen(QColor(220, 40, 40), 1.5));
    const double x = xAtTime(m_cursor);
    p.drawLine(QPointF(x, 0), QPointF(x, height()));
}

void WaveformView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton)
        emit seekRequested(timeAtX(event->position().x()));
}

void WaveformView::mouseMoveEvent(QMouseEvent *event)
{
    if (event->buttons() & Qt::LeftButton)
        emit seekRequested(timeAtX(event->position().x()));
}

}  // namespace aubs
