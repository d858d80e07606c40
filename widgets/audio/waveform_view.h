#pragma once
// The waveform: the min/max envelope of one audio stream per pixel column, from its PeakCache,
// over a span of clock time, with the clock's cursor. A click seeks. When there is no audio to
// draw it says why (no audio stream, a codec this build cannot decode, still reading ...).

#include "core/audio/peak_cache.h"

#include <QWidget>
#include <memory>

namespace aubs {

class WaveformView : public QWidget {
    Q_OBJECT
public:
    explicit WaveformView(QWidget *parent = nullptr);

    // The cache to draw and the clock time of its sample 0 (the track's offset plus the
    // stream's start against the video). Null: draw the message instead.
    void setCache(std::shared_ptr<const audio::PeakCache> cache, double clockOffset);
    void setClockOffset(double seconds);
    void setMessage(const QString &text);
    void setTimeRange(double from, double to);
    void setCursorTime(double seconds);
    void setMuted(bool muted);

    double visibleFrom() const { return m_from; }
    double visibleTo() const { return m_to; }
    const audio::PeakCache *cache() const { return m_cache.get(); }
    const QString &message() const { return m_message; }
    QSize sizeHint() const override { return {800, 120}; }

signals:
    void seekRequested(double seconds);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;

private:
    double timeAtX(double x) const;
    double xAtTime(double t) const;

    std::shared_ptr<const audio::PeakCache> m_cache;
    double m_offset = 0.0;
    double m_from = 0.0;
    double m_to = 10.0;
    double m_cursor = 0.0;
    bool m_muted = false;
    QString m_message;
    std::vector<float> m_lo, m_hi;  // per column, reused between paints
};

}  // namespace aubs
