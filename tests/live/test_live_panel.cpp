// The Live panel as a user drives it: Listen on a free port, a phone (a sender in the test)
// appears with its counters, Record / Stop writes the take and adds it to the session.

#include "core/live/livelink_packet.h"
#include "live_test_support.h"
#include "widgets/live/live_panel.h"
#include "sound_server.h"
#include "test_support.h"
#include "widgets/session/session.h"

#include <QCheckBox>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUdpSocket>
#include <QtEndian>

using namespace aubs;
using aubs::test::phonePacket;

class TestLivePanel : public QObject {
    Q_OBJECT
private slots:
    void recordsATakeIntoTheSession()
    {
        Session session;
        LivePanel panel(session);
        auto edits = panel.findChildren<QLineEdit *>(QString(), Qt::FindDirectChildrenOnly);
        QCOMPARE(edits.size(), 3);
        edits[0]->setText(QStringLiteral("127.0.0.1"));
        QTemporaryDir tmp;
        edits[1]->setText(tmp.filePath(QStringLiteral("take")));
        panel.findChild<QSpinBox *>()->setValue(0);
        const auto buttons = panel.findChildren<QPushButton *>(QString(), Qt::FindDirectChildrenOnly);
        QPushButton *listen = buttons[0], *record = buttons[1];
        QVERIFY(!record->isEnabled());
        listen->click();
        QVERIFY(record->isEnabled());
        auto *log = panel.findChild<QPlainTextEdit *>();
        const QString text = log->toPlainText();
        const qsizetype at = text.lastIndexOf(QStringLiteral("port "));
        QVERIFY2(at > 0, qPrintable(text));
        const quint16 port = quint16(text.mid(at + 5).trimmed().toUInt());
        QVERIFY(port != 0);

        QUdpSocket phone;
        record->click();
        for (int f = 0; f < 30; ++f)
            phone.writeDatagram(encodePacket(phonePacket(1000 + f)), QHostAddress::LocalHost, port);
        auto *table = panel.findChild<QTableWidget *>();
        QVERIFY(QTest::qWaitFor([&] { return table->rowCount() == 1 && table->item(0, 3) && table->item(0, 3)->text() == QLatin1String("30"); }, 10000));
        QVERIFY(record->text().contains(QStringLiteral("30")));
        record->click();  // Stop
        QCOMPARE(session.trackCount(), 1);
        QCOMPARE(session.track(0).role, TrackRole::GroundTruth);
        QCOMPARE(session.track(0).track->sampleCount(), 30);
        QCOMPARE(session.track(0).track->value(29, session.track(0).track->channelIndex(QStringLiteral("eyeBlinkLeft"))),
                 phonePacket(1029).values[0]);
        QVERIFY2(log->toPlainText().contains(QStringLiteral("take added to the session")), qPrintable(log->toPlainText()));
        QVERIFY2(QFileInfo::exists(tmp.filePath(QStringLiteral("take/take.aubs"))), qPrintable(log->toPlainText()));
    }

    // The microphone (a private PulseAudio's null source) recorded beside the take.
    void recordsTheMicrophoneBesideTheTake()
    {
        aubs::test::SoundServer server;
        if (!server.start())
            AUBS_SKIP_UNLESS_CI(server.error());
        Session session;
        LivePanel panel(session);
        auto edits = panel.findChildren<QLineEdit *>(QString(), Qt::FindDirectChildrenOnly);
        edits[0]->setText(QStringLiteral("127.0.0.1"));
        QTemporaryDir tmp;
        edits[1]->setText(tmp.filePath(QStringLiteral("take")));
        panel.findChild<QSpinBox *>()->setValue(0);
        panel.findChild<QCheckBox *>()->setChecked(true);
        const auto buttons = panel.findChildren<QPushButton *>(QString(), Qt::FindDirectChildrenOnly);
        buttons[0]->click();
        buttons[1]->click();  // Record
        const QString wav = tmp.filePath(QStringLiteral("take/audio/audio.wav"));
        QVERIFY(QTest::qWaitFor([&] { return QFileInfo(wav).size() > 44 + 4800; }, 30000));  // 50 ms of audio arrived
        buttons[1]->click();  // Stop: no phone sent anything, the audio stays
        auto *log = panel.findChild<QPlainTextEdit *>();
        QVERIFY2(log->toPlainText().contains(QStringLiteral("audio: ")), qPrintable(log->toPlainText()));
        QVERIFY(log->toPlainText().contains(QStringLiteral("no sample arrived")));
        QFile f(wav);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.read(44);
        QCOMPARE(qint64(qFromLittleEndian<quint32>(head.constData() + 40)), f.size() - 44);
    }
};

QTEST_MAIN(TestLivePanel)
#include "test_live_panel.moc"
