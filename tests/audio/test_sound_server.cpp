// The private sound server of tests/sound_server.h: it starts without touching anything
// system-wide, has its null sink and null source, and what is played into the sink comes back
// out of the sink's monitor (the loop every playback test relies on).

#include "sound_server.h"
#include "test_support.h"

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <vector>

class TestSoundServer : public QObject {
    Q_OBJECT
private slots:
    void monitorRecordsWhatIsPlayed();
};

void TestSoundServer::monitorRecordsWhatIsPlayed()
{
    aubs::test::SoundServer server;
    if (!server.start())
        AUBS_SKIP_UNLESS_CI(server.error());
    QCOMPARE(server.pactl({QStringLiteral("get-source-volume"), server.sourceName()}), 0);
    QCOMPARE(server.pactl({QStringLiteral("get-sink-volume"), server.sinkName()}), 0);

    QTemporaryDir dir;
    const QString recorded = dir.filePath(QStringLiteral("monitor.raw"));
    QProcess recorder;
    QVERIFY(server.recordMonitor(recorder, recorded));
    QTest::qWait(300);

    // One second of a 440 Hz tone at amplitude 0.5, played with pacat into the null sink.
    const int rate = 48000;
    QByteArray tone(rate * int(sizeof(float)), Qt::Uninitialized);
    auto *samples = reinterpret_cast<float *>(tone.data());
    for (int i = 0; i < rate; ++i)
        samples[i] = float(0.5 * std::sin(2.0 * M_PI * 440.0 * i / rate));
    QProcess player;
    player.start(QStringLiteral("pacat"), {QStringLiteral("--playback"), QStringLiteral("--device=") + server.sinkName(),
                                           QStringLiteral("--format=float32le"), QStringLiteral("--rate=48000"),
                                           QStringLiteral("--channels=1"), QStringLiteral("--raw")});
    QVERIFY(player.waitForStarted(5000));
    player.write(tone);
    player.closeWriteChannel();
    QVERIFY(player.waitForFinished(10000));
    QCOMPARE(player.exitCode(), 0);
    QTest::qWait(300);
    aubs::test::SoundServer::stopRecording(recorder);

    QFile f(recorded);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    const auto *got = reinterpret_cast<const float *>(bytes.constData());
    const qsizetype n = bytes.size() / qsizetype(sizeof(float));
    QVERIFY2(n > rate, qPrintable(QStringLiteral("only %1 samples recorded").arg(n)));
    double peak = 0.0;
    qsizetype loud = 0;
    for (qsizetype i = 0; i < n; ++i) {
        peak = std::max(peak, double(std::abs(got[i])));
        loud += std::abs(got[i]) > 0.25;
    }
    // The tone comes back at its level (the sink's volume is 100%), and lasts about a second.
    QVERIFY2(std::abs(peak - 0.5) < 0.02, qPrintable(QString::number(peak)));
    QVERIFY2(loud > rate / 3 && loud < rate, qPrintable(QString::number(loud)));
}

QTEST_GUILESS_MAIN(TestSoundServer)
#include "test_sound_server.moc"
