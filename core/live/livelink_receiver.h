#pragma once
// Receives Live Link Face's stream on a UDP address and port (default 11111), from any number
// of phones at once. Every datagram is stamped with the host clock (host_clock.h) as it is read,
// parsed (livelink_packet.h), and either refused (counted per reason) or handed on as a sample
// of its subject, with the phone's own frame time beside the arrival time.

#include "core/live/frame_sequence.h"
#include "core/live/livelink_packet.h"

#include <QHostAddress>
#include <QObject>
#include <QUdpSocket>
#include <array>
#include <vector>

namespace aubs::live {

constexpr quint16 kDefaultPort = 11111;

struct Sample {
    qint64 hostNs = 0;  // arrival on the host clock
    FrameTime time;     // the phone's
    std::array<float, kValueCount> values{};  // packetChannelOrder()
};

// One phone: its device id and name (a phone renamed in the app is a new subject).
struct Subject {
    QString deviceId;
    QString name;
    QHostAddress from;
    qint64 packets = 0;     // accepted datagrams
    qint64 headerOnly = 0;  // of which header-only
    qint64 lastArrivalNs = 0;
    FrameSequence sequence;  // loss, repeats, reordering of the full packets
};

class Receiver : public QObject {
    Q_OBJECT
public:
    // More phones than this at once is not a capture but noise: further subjects are refused.
    static constexpr int kMaxSubjects = 64;

    explicit Receiver(QObject *parent = nullptr);

    // Binds to address:port (port 0: an ephemeral one, see port()). False with a translated
    // reason when it cannot, e.g. the port is in use.
    bool listen(const QHostAddress &address, quint16 port, QString *error);
    void close();
    bool isListening() const;
    quint16 port() const;

    qint64 datagrams() const { return m_datagrams; }
    qint64 refused() const;
    qint64 refused(PacketError e) const { return m_refused[size_t(e)]; }
    qint64 refusedSubjects() const { return m_refusedSubjects; }
    const QString &lastRefusal() const { return m_lastRefusal; }
    const std::vector<Subject> &subjects() const { return m_subjects; }

    // Reads every datagram waiting now (also called by the socket's readyRead).
    void readPending();

signals:
    void subjectAdded(int subject);
    void sampleReceived(int subject, const aubs::live::Sample &sample);
    // Every datagram as it came, accepted or not (for raw captures).
    void datagramReceived(const QByteArray &bytes, qint64 hostNs);
    void datagramRefused(aubs::live::PacketError error, const QString &reason);

private:
    void handle(const QByteArray &bytes, qint64 hostNs, const QHostAddress &from);
    int subjectIndex(const Packet &p, const QHostAddress &from);

    QUdpSocket m_socket;
    qint64 m_datagrams = 0, m_refusedSubjects = 0;
    std::array<qint64, kPacketErrorCount> m_refused{};
    QString m_lastRefusal;
    std::vector<Subject> m_subjects;
};

}  // namespace aubs::live
