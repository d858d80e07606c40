#include "widgets/video/video_widget.h"

#include "core/project/project.h"
#include "widgets/session/session.h"
#include "widgets/video/video_worker.h"

#include <QPainter>
#include <cmath>

namespace aubs {

VideoWidget::VideoWidget(Session &session, QWidget *parent) : QWidget(parent), m_session(session)
{
    setMinimumSize(160, 90);
    setAttribute(Qt::WA_OpaquePaintEvent);
    connect(&session, &Session::tracksChanged, this, &VideoWidget::chooseTrack);
    connect(&session, &Session::trackChanged, this, &VideoWidget::chooseTrack);
    connect(&session, &Session::recordingReplaced, this, &VideoWidget::chooseTrack);
    connect(&session, &Session::selectedTrackChanged, this, &VideoWidget::chooseTrack);
    connect(&session, &Session::trackOffsetChanged, this, &VideoWidget::requestFrame);
    connect(session.clock(), &Clock::timeChanged, this, &VideoWidget::requestFrame);
    chooseTrack();
}

VideoWidget::~VideoWidget() = default;

void VideoWidget::chooseTrack()
{
    int track = -1;
    const int selected = m_session.selectedTrack();
    if (selected >= 0 && m_session.track(selected).video && !isMissing(m_session.track(selected)))
        track = selected;
    for (int i = 0; track < 0 && i < m_session.trackCount(); ++i)
        if (m_session.track(i).video && !isMissing(m_session.track(i)))
            track = i;
    const QString path = track >= 0 ? m_session.track(track).video->path : QString();
    m_track = track;
    if (path != m_path) {
        m_path = path;
        m_worker.reset();
        m_image = QImage();
        m_shownIndex = -1;
        m_error.clear();
        if (!path.isEmpty()) {
            m_worker = std::make_unique<VideoWorker>(path);
            connect(m_worker.get(), &VideoWorker::frameReady, this,
                    [this](const QImage &image, int index, double timestamp, qint64, bool exact) {
                        m_image = image;
                        m_shownIndex = index;
                        m_shownTimestamp = timestamp;
                        m_shownIsExact = exact;
                        update();
                    });
            connect(m_worker.get(), &VideoWorker::failed, this, [this](const QString &message) {
                m_error = message;
                update();
            });
            m_worker->start();
        }
    }
    requestFrame();
    update();
}

double VideoWidget::videoTime() const
{
    return m_track >= 0 ? m_session.trackTime(m_track, m_session.clock()->time()) : 0.0;
}

int VideoWidget::wantedFrame() const
{
    if (m_track < 0)
        return -1;
    const VideoInfo &v = *m_session.track(m_track).video;
    const double t = videoTime();
    if (t < 0 || t >= v.duration())
        return -1;
    return std::min(v.frameCount - 1, int(std::floor(t * v.fps + 1e-6)));
}

bool VideoWidget::isSettled() const
{
    if (!m_error.isEmpty() || !m_worker)
        return true;
    const int wanted = wantedFrame();
    return wanted < 0 || (m_worker->isIdle() && m_shownIndex == wanted);
}

void VideoWidget::requestFrame()
{
    // Repaint only when what is painted changes: a new frame repaints when it arrives, and a
    // repaint per clock tick (60 Hz) of an unchanged frame is GUI time playback needs elsewhere.
    const bool outside = wantedFrame() < 0;
    if (outside || outside != m_wasOutside)
        update();  // the caption counts down to the start, or the frame reappears
    m_wasOutside = outside;
    if (m_worker && !outside)
        m_worker->request(videoTime(), size() * devicePixelRatioF());
}

void VideoWidget::resizeEvent(QResizeEvent *)
{
    requestFrame();
}

void VideoWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(24, 24, 24));
    p.setPen(QColor(220, 220, 220));
    if (!m_error.isEmpty()) {
        p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, m_error);
        return;
    }
    if (m_track < 0) {
        p.drawText(rect(), Qt::AlignCenter, tr("No video: drop an mp4, mkv, avi, wmv or mov file here"));
        return;
    }
    const VideoInfo &v = *m_session.track(m_track).video;
    const double t = videoTime();
    const bool outside = t < 0 || t >= v.duration();
    if (!m_image.isNull() && !outside) {
        const QSize fitted = m_image.size().scaled(size(), Qt::KeepAspectRatio);
        const QRect target(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        p.drawImage(target, m_image);
    }
    QString caption;
    if (outside)
        caption = t < 0 ? tr("The video starts in %1 s").arg(-t, 0, 'f', 2) : tr("The video has ended");
    else if (m_shownIsExact)
        caption = tr("frame %1 / %2 · %3 s").arg(m_shownIndex).arg(v.frameCount).arg(m_shownTimestamp, 0, 'f', 3);
    else
        caption = tr("≈ frame %1 / %2 · %3 s, decoding the exact frame").arg(m_shownIndex).arg(v.frameCount).arg(m_shownTimestamp, 0, 'f', 3);
    const QRect box = p.fontMetrics().boundingRect(caption).adjusted(-5, -3, 5, 3);
    const QRect placed = box.translated(8 - box.left(), height() - 8 - box.bottom());
    p.fillRect(placed, QColor(0, 0, 0, 150));
    p.drawText(placed, Qt::AlignCenter, caption);
}

}  // namespace aubs
