#include "core/live/capture_sender.h"

namespace aubs::live {

CaptureSender::CaptureSender(QByteArray bytes, RawCapture capture, QObject *parent)
    : QObject(parent), m_bytes(std::move(bytes)), m_capture(std::move(capture)), m_due(replaySchedule(m_capture))
{
    m_timer.setSingleShot(true);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &CaptureSender::sendDue);
}

void CaptureSender::start(const QHostAddress &address, quint16 port)
{
    m_address = address;
    m_port = port;
    m_next = 0;
    m_maxLatenessNs = 0;
    m_clock.start();
    sendDue();
}

void CaptureSender::stop()
{
    m_timer.stop();
}

void CaptureSender::sendDue()
{
    const qint64 now = m_clock.nsecsElapsed();
    while (m_next < total() && m_due[size_t(m_next)] <= now) {
        const CapturedPacket &p = m_capture.packets[size_t(m_next)];
        if (m_socket.writeDatagram(m_bytes.constData() + p.offset, p.length, m_address, m_port) != p.length) {
            emit failed(tr("cannot send packet %1 to %2 port %3: %4").arg(m_next + 1).arg(m_address.toString()).arg(m_port).arg(m_socket.errorString()));
            return;
        }
        m_maxLatenessNs = std::max(m_maxLatenessNs, now - m_due[size_t(m_next)]);
        ++m_next;
    }
    if (m_next == total()) {
        emit finished();
        return;
    }
    // Qt's timers count milliseconds: wake at the due millisecond (or at once), send what is due.
    m_timer.start(int(std::max<qint64>(0, (m_due[size_t(m_next)] - m_clock.nsecsElapsed()) / 1000000)));
}

}  // namespace aubs::live
