// The Audio panel on a real speech video (espeak-ng + ffmpeg): the peak cache is built in the
// background and drawn, the view follows the curves' time range and the clock, a click seeks,
// and a video without audio says why it is silent.

#include "audio_fixtures.h"
#include "core/io/video_probe.h"
#include "test_support.h"
#include "widgets/audio/audio_panel.h"
#include "widgets/audio/waveform_view.h"
#include "widgets/session/session.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace aubs;

class TestAudioPanel : public QObject {
    Q_OBJECT
private slots:
    void showsTheSpeechOnTheClock();
};

void TestAudioPanel::showsTheSpeechOnTheClock()
{
    QTemporaryDir dir;
    QString why;
    const QString speech = test::speechWithPauses(QDir(dir.path()), &why);
    const QString video = speech.isEmpty() ? QString()
                                           : test::videoWithAudio(QDir(dir.path()), QStringLiteral("v.mov"), speech, 0.040,
                                                                  QStringLiteral("pcm_s16le"), 6.0, &why);
    if (video.isEmpty())
        AUBS_SKIP_UNLESS_CI(why);
    Session session;
    RecordingTrack rt;
    rt.name = QStringLiteral("video");
    rt.role = TrackRole::Video;
    rt.video = probeVideo(video);
    rt.offsetSeconds = 1.0;
    QVERIFY(session.addTrack(rt) >= 0);
    AudioPanel panel(session);
    panel.resize(800, 120);
    panel.show();
    QCOMPARE(panel.audioTrack(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(panel.isReady(), 20000);
    QCOMPARE(panel.view()->cache()->sampleRate(), 48000);

    session.setViewSettings(QStringLiteral("curves"), QJsonObject{{QStringLiteral("time_range"), QJsonArray{2.0, 4.0}}});
    QCOMPARE(panel.view()->visibleFrom(), 2.0);
    QCOMPARE(panel.view()->visibleTo(), 4.0);

    // The speech begins 0.5 s into the audio, which starts 40 ms after the video, which starts
    // at 1 s on the clock: the first column with a wave is the one at 1.54 s.
    QImage image(panel.view()->size(), QImage::Format_ARGB32);
    session.setViewSettings(QStringLiteral("curves"), QJsonObject{{QStringLiteral("time_range"), QJsonArray{1.0, 3.0}}});
    panel.view()->render(&image);
    int firstLoud = -1;
    for (int x = 0; x < image.width() && firstLoud < 0; ++x) {
        int coloured = 0;
        for (int y = 0; y < image.height(); ++y)
            coloured += image.pixelColor(x, y) == panel.view()->palette().color(QPalette::Highlight);
        if (coloured > 4)
            firstLoud = x;
    }
    const double firstLoudTime = 1.0 + 2.0 * firstLoud / image.width();
    QVERIFY2(std::abs(firstLoudTime - 1.54) < 0.02, qPrintable(QString::number(firstLoudTime)));

    QTest::mouseClick(panel.view(), Qt::LeftButton, {}, QPoint(panel.view()->width() / 2, 10));
    QVERIFY2(std::abs(session.clock()->time() - 2.0) < 0.01, qPrintable(QString::number(session.clock()->time())));

    // A video without audio: the panel says why it is silent.
    const QString silent = QDir(dir.path()).filePath(QStringLiteral("silent.mp4"));
    QVERIFY(test::runTool(QStringLiteral("ffmpeg"), {QStringLiteral("-v"), QStringLiteral("error"), QStringLiteral("-y"),
                                                     QStringLiteral("-f"), QStringLiteral("lavfi"), QStringLiteral("-i"),
                                                     QStringLiteral("testsrc=size=64x48:rate=10:duration=1"), silent}, &why));
    RecordingTrack quiet;
    quiet.name = QStringLiteral("silent");
    quiet.role = TrackRole::Video;
    quiet.video = probeVideo(silent);
    const int q = session.addTrack(quiet);
    session.setSelectedTrack(q);
    QCOMPARE(panel.audioTrack(), q);
    QVERIFY(!panel.isReady());
    QVERIFY2(panel.view()->message().contains(QStringLiteral("has no audio stream")), qPrintable(panel.view()->message()));
}

QTEST_MAIN(TestAudioPanel)
#include "test_audio_panel.moc"
