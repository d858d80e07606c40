// The microphone path of a take on a real sound server: a private PulseAudio with a null source
// (tests/sound_server.h) as the microphone, recorded through Qt Multimedia's QAudioSource.

#include "core/live/host_clock.h"
#include "sound_server.h"
#include "test_support.h"
#include "widgets/live/microphone_recorder.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <QtEndian>

using namespace aubs;

class TestMicrophoneRecorder : public QObject {
    Q_OBJECT
private slots:
    void recordsAWavWithHostTimes()
    {
        aubs::test::SoundServer server;
        if (!server.start())
            AUBS_SKIP_UNLESS_CI(server.error());
        QTemporaryDir tmp;
        const qint64 before = live::hostClockNs();
        MicrophoneRecorder mic(tmp.path());
        QString error;
        QVERIFY2(mic.start(&error), qPrintable(error));
        const qint64 want = mic.format().sampleRate() / 2;  // half a second of audio
        QVERIFY(QTest::qWaitFor([&] { return mic.frames() >= want; }, 30000));
        QCOMPARE(mic.stop(), QString());
        const qint64 after = live::hostClockNs();

        QFile wav(mic.wavPath());
        QVERIFY(wav.open(QIODevice::ReadOnly));
        const QByteArray bytes = wav.readAll();
        QVERIFY(bytes.size() >= 44);
        QVERIFY(bytes.startsWith("RIFF") && bytes.mid(8, 8) == "WAVEfmt ");
        const quint32 data = qFromLittleEndian<quint32>(bytes.constData() + 40);
        QCOMPARE(qint64(data), qint64(bytes.size() - 44));  // sizes written by stop()
        QCOMPARE(qint64(data) / mic.format().bytesPerFrame(), mic.frames());
        QCOMPARE(qFromLittleEndian<quint16>(bytes.constData() + 34), quint16(16));

        QFile blocks(mic.blocksPath());
        QVERIFY(blocks.open(QIODevice::ReadOnly));
        QCOMPARE(blocks.readLine(), QByteArray("first_frame,host_ns\n"));
        qint64 previousFrame = -1, previousNs = before;
        int lines = 0;
        while (!blocks.atEnd()) {
            const QList<QByteArray> f = blocks.readLine().trimmed().split(',');
            QCOMPARE(f.size(), qsizetype(2));
            QVERIFY(f[0].toLongLong() > previousFrame);
            QVERIFY(f[1].toLongLong() >= previousNs && f[1].toLongLong() <= after);
            previousFrame = f[0].toLongLong();
            previousNs = f[1].toLongLong();
            ++lines;
        }
        QVERIFY(lines > 0);
    }
};

QTEST_MAIN(TestMicrophoneRecorder)
#include "test_microphone_recorder.moc"
