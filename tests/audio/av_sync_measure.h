#pragma once
// The A/V sync measurement shared by test_audio_player (8 s) and bench_av_sync (10 minutes):
// a click track (a 2 ms click every second, on exact samples) played by AudioPlayer slaved to a
// Clock through a private PulseAudio (tests/sound_server.h), whose null sink's monitor parec
// records. Each click's arrival at the sink is compared with the moment the clock shows the
// click's time.
//
// Two timelines are put on one monotonic clock (QElapsedTimer):
//   - the clock's: every timeChanged is logged with the monotonic time it was emitted; a straight
//     line through them maps clock time to monotonic time (the clock is itself a line: t0 +
//     elapsed * speed);
//   - the recording's: sample n of the monitor was captured at T0 + n / rate. T0 is estimated
//     from the chunks' arrival: every chunk arrives after its last sample was captured, so
//     T0 <= arrival - samplesSoFar / rate for every chunk, and the smallest of these bounds is
//     T0 plus the smallest transport delay (parec asks for 5 ms). The errors below are therefore
//     late by at most that delay, never early.
// The error of click k is (T0 + r_k / rate) - (monotonic time the clock shows k seconds);
// positive: the sound comes late.

#include "core/audio/wav_writer.h"
#include "sound_server.h"
#include "widgets/audio/audio_player.h"
#include "widgets/session/clock.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <cmath>
#include <vector>

namespace aubs::test {

struct SyncResult {
    QString error;                  // empty when measured
    std::vector<double> clickError;  // seconds per click, in order
    int resyncs = 0;                 // times the player repositioned itself to follow the clock
    std::vector<double> heardMinusClock;  // per clock tick while playing, seconds
    double maxAbs() const
    {
        double m = 0.0;
        for (double e : clickError)
            m = std::max(m, std::abs(e));
        return m;
    }
    double mean() const
    {
        double s = 0.0;
        for (double e : clickError)
            s += e;
        return clickError.empty() ? 0.0 : s / double(clickError.size());
    }
    // Least-squares slope of the error over the click times: seconds of drift per minute.
    double driftPerMinute() const
    {
        const double n = double(clickError.size());
        if (n < 2)
            return 0.0;
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (size_t k = 0; k < clickError.size(); ++k) {
            const double x = double(k + 1);
            sx += x;
            sy += clickError[k];
            sxx += x * x;
            sxy += x * clickError[k];
        }
        return (n * sxy - sx * sy) / (n * sxx - sx * sx) * 60.0;
    }
};

inline bool writeClickTrack(const QString &path, double seconds, int rate)
{
    const qint64 n = qint64(seconds * rate);
    std::vector<qint16> pcm(size_t(n), 0);
    for (qint64 k = 1; k * rate < n; ++k)
        for (int i = 0; i < rate / 500; ++i)
            pcm[size_t(k * rate + i)] = qint16(29000 * (i % 2 ? -1 : 1));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    const QByteArray h = audio::wavHeader(rate, 1, quint64(n) * 2, audio::WavSamples::Pcm16);
    return f.write(h) == h.size()
        && f.write(reinterpret_cast<const char *>(pcm.data()), n * 2) == n * 2;
}

// Plays `seconds` of clicks from clock time 0 and measures. The server must be started first
// (before anything in the process touches Qt Multimedia).
inline SyncResult measureSync(SoundServer &server, double seconds)
{
    SyncResult result;
    constexpr int rate = 48000;
    QTemporaryDir dir;
    const QString wav = dir.filePath(QStringLiteral("clicks.wav"));
    if (!writeClickTrack(wav, seconds + 1.0, rate)) {
        result.error = QStringLiteral("cannot write the click track");
        return result;
    }
    QElapsedTimer mono;
    mono.start();

    // The monitor's samples, with the T0 bound from every chunk's arrival.
    std::vector<float> recorded;
    double t0 = 1e300;
    QByteArray pending;
    QProcess parec;
    QObject::connect(&parec, &QProcess::readyReadStandardOutput, [&] {
        const double arrival = double(mono.nsecsElapsed()) / 1e9;
        pending += parec.readAllStandardOutput();
        const qsizetype whole = pending.size() / 4 * 4;
        const auto *f = reinterpret_cast<const float *>(pending.constData());
        recorded.insert(recorded.end(), f, f + whole / 4);
        pending.remove(0, whole);
        t0 = std::min(t0, arrival - double(recorded.size()) / rate);
    });
    parec.start(QStringLiteral("parec"), {QStringLiteral("--device=") + server.sinkMonitor(),
                                          QStringLiteral("--format=float32le"), QStringLiteral("--rate=48000"),
                                          QStringLiteral("--channels=1"), QStringLiteral("--latency-msec=5"),
                                          QStringLiteral("--raw")});
    if (!parec.waitForStarted(5000)) {
        result.error = QStringLiteral("parec did not start");
        return result;
    }

    Clock clock;
    clock.setRange(0.0, seconds + 1.0);
    AudioPlayer player(clock);
    player.open(wav, -1, 0.0);
    if (!player.silenceReason().isEmpty()) {
        result.error = QStringLiteral("no sound: ") + player.silenceReason();
        return result;
    }
    std::vector<std::pair<double, double>> shown;  // (clock time, monotonic seconds)
    QObject::connect(&clock, &Clock::timeChanged, [&](double t) {
        if (clock.isPlaying()) {
            shown.emplace_back(t, double(mono.nsecsElapsed()) / 1e9);
            result.heardMinusClock.push_back(player.heardTime() - t);
        }
    });
    QEventLoop loop;
    QTimer::singleShot(500, &clock, [&] { clock.play(); });  // the recording runs first
    QTimer::singleShot(int((seconds + 1.2) * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    result.resyncs = player.resyncCount();
    clock.pause();
    parec.terminate();
    parec.waitForFinished(3000);

    // The clock as a line: monotonic = a + b * clock time.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto &[t, m] : shown) {
        sx += t;
        sy += m;
        sxx += t * t;
        sxy += t * m;
    }
    const double n = double(shown.size());
    if (n < 10) {
        result.error = QStringLiteral("the clock did not tick");
        return result;
    }
    const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double a = (sy - b * sx) / n;

    // Clicks: the first sample above 0.3 after at least 0.5 s below it.
    qint64 quietSince = 0;
    std::vector<qint64> clicks;
    for (qint64 i = 0; i < qint64(recorded.size()); ++i) {
        if (std::abs(recorded[size_t(i)]) > 0.3f) {
            if (i - quietSince > rate / 2)
                clicks.push_back(i);
            quietSince = i;
        }
    }
    for (size_t k = 0; k < clicks.size(); ++k) {
        const double heardAt = t0 + double(clicks[k]) / rate;
        const double clickTime = std::round((heardAt - a) / b);  // which click: the nearest second
        if (clickTime < 1.0 || clickTime > seconds)
            continue;
        result.clickError.push_back(heardAt - (a + b * clickTime));
    }
    if (result.clickError.empty())
        result.error = QStringLiteral("no click was recorded");
    return result;
}

}  // namespace aubs::test
