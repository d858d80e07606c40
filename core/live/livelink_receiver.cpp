#include "core/live/livelink_receiver.h"

#include "core/live/host_clock.h"

#include <QNetworkDatagram>
#include <numeric>

namespace aubs::live {

Receiver::Receiver(QObject *parent) : QObject(parent)
{
    connect(&m_socket, &QUdpSocket::readyRead, this, &Receiver::readPending);
}

bool Receiver::listen(const QHostAddress &address, quint16 port, QString *error)
{
    close();
    if (m_socket.bind(address, port, QUdpSocket::DontShareAddress))
        return true;
    if (error)
        *error = tr("cannot listen on %1 port %2: %3").arg(address.toString()).arg(port).arg(m_socket.errorString());
    return false;
}

void Receiver::close()
{
    m_socket.close();
}

bool Receiver::isListening() const
{
    return m_socket.state() == QAbstractSocket::BoundState;
}

quint16 Receiver::port() const
{
    return m_socket.localPort();
}

qint64 Receiver::refused() const
{
    return std::accumulate(m_refused.begin(), m_refused.end(), qint64(0));
}

void Receiver::readPending()
{
    while (m_socket.hasPendingDatagrams()) {
        const QNetworkDatagram d = m_socket.receiveDatagram();  // at most the 64 KiB a datagram can hold
        handle(d.data(), hostClockNs(), d.senderAddress());
    }
}

void Receiver::handle(const QByteArray &bytes, qint64 hostNs, const QHostAddress &from)
{
    ++m_datagrams;
    emit datagramReceived(bytes, hostNs);
    ParseResult r = parsePacket(bytes);
    if (!r.packet) {
        ++m_refused[size_t(r.error)];
        m_lastRefusal = tr("datagram of %1 bytes from %2 dropped: %3").arg(bytes.size()).arg(from.toString(), r.reason);
        emit datagramRefused(r.error, m_lastRefusal);
        return;
    }
    const int index = subjectIndex(*r.packet, from);
    if (index < 0)
        return;
    Subject &s = m_subjects[size_t(index)];
    ++s.packets;
    s.lastArrivalNs = hostNs;
    if (!r.packet->hasValues) {
        ++s.headerOnly;
        return;
    }
    const FrameSequence::Arrival arrival = s.sequence.add(r.packet->time.frame);
    if (arrival == FrameSequence::Arrival::Repeat)
        return;  // the same frame again: one sample per frame
    Sample sample;
    sample.hostNs = hostNs;
    sample.time = r.packet->time;
    sample.values = r.packet->values;
    emit sampleReceived(index, sample);
}

int Receiver::subjectIndex(const Packet &p, const QHostAddress &from)
{
    for (size_t i = 0; i < m_subjects.size(); ++i)
        if (m_subjects[i].deviceId == p.deviceId && m_subjects[i].name == p.subject)
            return int(i);
    if (int(m_subjects.size()) >= kMaxSubjects) {
        ++m_refusedSubjects;
        m_lastRefusal = tr("subject '%1' from %2 ignored: already %3 subjects").arg(p.subject, from.toString()).arg(kMaxSubjects);
        return -1;
    }
    Subject s;
    s.deviceId = p.deviceId;
    s.name = p.subject;
    s.from = from;
    m_subjects.push_back(std::move(s));
    emit subjectAdded(int(m_subjects.size()) - 1);
    return int(m_subjects.size()) - 1;
}

}  // namespace aubs::live
