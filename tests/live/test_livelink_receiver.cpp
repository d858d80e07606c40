// The UDP receiver over loopback with a sender in the test: two phones, lost, repeated,
// reordered, truncated and foreign datagrams, a port in use.

#include "core/live/host_clock.h"
#include "core/live/livelink_receiver.h"
#include "live_test_support.h"
#include "test_support.h"

#include <QSignalSpy>
#include <QTest>
#include <QUdpSocket>

using namespace aubs;
using namespace aubs::live;
using aubs::test::phonePacket;

namespace {

// Waits (bounded) until the receiver has seen n datagrams.
bool receivedAll(Receiver &r, qint64 n)
{
    return QTest::qWaitFor([&] { return r.datagrams() >= n; }, 10000);
}

}  // namespace

class TestLiveLinkReceiver : public QObject {
    Q_OBJECT
private slots:
    void receivesTwoPhonesAndCountsEveryAnomaly()
    {
        Receiver receiver;
        QString error;
        QVERIFY2(receiver.listen(QHostAddress::LocalHost, 0, &error), qPrintable(error));
        QVERIFY(receiver.port() != 0);
        std::vector<std::pair<int, Sample>> samples;
        connect(&receiver, &Receiver::sampleReceived, this, [&](int s, const Sample &x) { samples.emplace_back(s, x); });
        QSignalSpy added(&receiver, &Receiver::subjectAdded);

        QUdpSocket phone;
        const auto send = [&](const QByteArray &b) { QCOMPARE(phone.writeDatagram(b, QHostAddress::LocalHost, receiver.port()), qint64(b.size())); };
        const qint64 before = hostClockNs();
        send(encodePacket(phonePacket(1000, QStringLiteral("A"), false)));  // header-only: announces A
        for (int f : {1000, 1001, 1003, 1002, 1004, 1004, 1007})        // 1005, 1006 lost; 1002 late; 1004 twice
            send(encodePacket(phonePacket(f, QStringLiteral("A"))));
        for (int f : {50, 51, 52})
            send(encodePacket(phonePacket(f, QStringLiteral("B"))));
        const QByteArray full = encodePacket(phonePacket(1008, QStringLiteral("A")));
        send(full.left(100));                                  // truncated
        send(QByteArray("GET / HTTP/1.1\r\n\r\n"));            // foreign
        QByteArray other = full;
        other[0] = 5;
        send(other);                                            // another version
        QVERIFY(receivedAll(receiver, 1 + 7 + 3 + 3));

        QCOMPARE(added.count(), 2);
        QCOMPARE(receiver.subjects().size(), size_t(2));
        const Subject &a = receiver.subjects()[0];
        QCOMPARE(a.name, QStringLiteral("A"));
        QCOMPARE(a.packets, 8);
        QCOMPARE(a.headerOnly, 1);
        QCOMPARE(a.sequence.unique(), 6);
        QCOMPARE(a.sequence.lost(), 2);
        QCOMPARE(a.sequence.repeats(), 1);
        QCOMPARE(a.sequence.reordered(), 1);
        QCOMPARE(receiver.subjects()[1].sequence.lost(), 0);
        QCOMPARE(receiver.refused(), 3);
        QCOMPARE(receiver.refused(PacketError::Truncated), 1);
        QCOMPARE(receiver.refused(PacketError::Version), 2);
        QVERIFY(receiver.lastRefusal().contains(QStringLiteral("packet version 5")));

        QCOMPARE(samples.size(), size_t(6 + 3));  // the repeat is not a second sample
        QCOMPARE(samples[2].second.time.frame, 1003);
        QVERIFY(samples[2].second.values == phonePacket(1003, QStringLiteral("A")).values);
        for (size_t i = 0; i < samples.size(); ++i) {
            QVERIFY(samples[i].second.hostNs >= before);
            QVERIFY(samples[i].second.hostNs <= hostClockNs());
            if (i > 0)
                QVERIFY(samples[i].second.hostNs >= samples[i - 1].second.hostNs);
        }
        QCOMPARE(samples.back().first, 1);
    }

    void aPortInUseIsReported()
    {
        QUdpSocket holder;
        QVERIFY(holder.bind(QHostAddress::LocalHost, 0));
        Receiver receiver;
        QString error;
        QVERIFY(!receiver.listen(QHostAddress::LocalHost, holder.localPort(), &error));
        QVERIFY2(error.contains(QString::number(holder.localPort())), qPrintable(error));
        QVERIFY2(error.contains(QStringLiteral("cannot listen")), qPrintable(error));
        QVERIFY(!receiver.isListening());
    }

    void listensOnIpv6Loopback()
    {
        Receiver receiver;
        QString error;
        if (!receiver.listen(QHostAddress::LocalHostIPv6, 0, &error))
            AUBS_SKIP_UNLESS_CI(QStringLiteral("no IPv6 loopback here: ") + error);
        QUdpSocket phone;
        const QByteArray b = encodePacket(phonePacket(1));
        QCOMPARE(phone.writeDatagram(b, QHostAddress::LocalHostIPv6, receiver.port()), qint64(b.size()));
        QVERIFY(receivedAll(receiver, 1));
        QCOMPARE(receiver.subjects().size(), size_t(1));
    }

    void subjectsAreBounded()
    {
        Receiver receiver;
        QString error;
        QVERIFY(receiver.listen(QHostAddress::LocalHost, 0, &error));
        QUdpSocket phone;
        const int n = Receiver::kMaxSubjects + 5;
        for (int i = 0; i < n; ++i) {
            const QByteArray b = encodePacket(phonePacket(1, QStringLiteral("phone %1").arg(i)));
            phone.writeDatagram(b, QHostAddress::LocalHost, receiver.port());
            if (i % 16 == 15)
                QVERIFY(receivedAll(receiver, i + 1));  // keep within the socket's buffer
        }
        QVERIFY(receivedAll(receiver, n));
        QCOMPARE(int(receiver.subjects().size()), Receiver::kMaxSubjects);
        QCOMPARE(receiver.refusedSubjects(), 5);
    }
};

QTEST_GUILESS_MAIN(TestLiveLinkReceiver)
#include "test_livelink_receiver.moc"
