#pragma once
// Sends a raw capture to a receiver at its original pace (replaySchedule in raw_capture.h), one
// datagram per packet, for tests and demos: `aubs live send`, the studio's own receiver.

#include "core/live/raw_capture.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QTimer>
#include <QUdpSocket>

namespace aubs::live {

class CaptureSender : public QObject {
    Q_OBJECT
public:
    CaptureSender(QByteArray bytes, RawCapture capture, QObject *parent = nullptr);

    // Starts sending to address:port; finished() or failed() follows.
    void start(const QHostAddress &address, quint16 port);
    void stop();

    qint64 sent() const { return m_next; }
    qint64 total() const { return qint64(m_capture.packets.size()); }
    // How late the latest packet left against its schedule, at most (the pace kept).
    qint64 maxLatenessNs() const { return m_maxLatenessNs; }

signals:
    void finished();
    void failed(const QString &reason);

private:
    void sendDue();

    QByteArray m_bytes;
    RawCapture m_capture;
    std::vector<qint64> m_due;
    QUdpSocket m_socket;
    QHostAddress m_address;
    quint16 m_port = 0;
    QElapsedTimer m_clock;
    QTimer m_timer;
    qint64 m_next = 0;
    qint64 m_maxLatenessNs = 0;
};

}  // namespace aubs::live
