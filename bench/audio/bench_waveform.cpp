// The waveform's figures: building the peak cache of an hour of 48 kHz audio (from samples in
// memory, and from a WAV file through the decoder: decoding included), and redrawing the
// waveform view (envelope + painting) at 1920 x 160 over the whole hour, a minute and a second.
// Prints one line per measurement: median of runs (and the best).
//   QT_QPA_PLATFORM=offscreen build/release/bench/audio/bench_waveform [--seconds 3600] [--runs 5]

#include "core/audio/audio_decoder.h"
#include "core/audio/peak_cache.h"
#include "core/audio/wav_writer.h"
#include "widgets/audio/waveform_view.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

using namespace aubs;

namespace {

std::pair<double, double> medianAndBestMs(int runs, const std::function<void()> &work)
{
    std::vector<double> ms;
    for (int r = 0; r < runs; ++r) {
        QElapsedTimer t;
        t.start();
        work();
        ms.push_back(double(t.nsecsElapsed()) / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms.front()};
}

// Speech-like: tone bursts with an envelope over noise.
std::vector<float> syntheticSpeech(qint64 n, int rate)
{
    std::vector<float> x(static_cast<size_t>(n));
    std::mt19937 rng(16);
    std::uniform_real_distribution<float> noise(-0.01f, 0.01f);
    for (qint64 i = 0; i < n; ++i) {
        const double t = double(i) / rate;
        const double envelope = std::max(0.0, std::sin(t * 2.1)) * (std::fmod(t, 3.0) < 2.2);
        x[size_t(i)] = float(0.6 * envelope * std::sin(2 * M_PI * 180 * t) * std::sin(2 * M_PI * 3.7 * t)) + noise(rng);
    }
    return x;
}

bool writeWav16(const QString &path, const std::vector<float> &x, int rate)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return false;
    const QByteArray h = audio::wavHeader(rate, 1, quint64(x.size()) * 2, audio::WavSamples::Pcm16);
    f.write(h);
    std::vector<qint16> pcm(1 << 20);
    for (size_t i = 0; i < x.size(); i += pcm.size()) {
        const size_t n = std::min(pcm.size(), x.size() - i);
        for (size_t k = 0; k < n; ++k)
            pcm[k] = qint16(std::lround(std::clamp(x[i + k], -1.0f, 1.0f) * 32767.0f));
        if (f.write(reinterpret_cast<const char *>(pcm.data()), qint64(n * 2)) != qint64(n * 2))
            return false;
    }
    return true;
}

}  // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("seconds"), QStringLiteral("Audio length (default 3600)."), QStringLiteral("s"),
                      QStringLiteral("3600")});
    parser.addOption({QStringLiteral("runs"), QStringLiteral("Runs per figure (default 5)."), QStringLiteral("n"),
                      QStringLiteral("5")});
    parser.addHelpOption();
    parser.process(app);
    const double seconds = parser.value(QStringLiteral("seconds")).toDouble();
    const int runs = std::max(1, parser.value(QStringLiteral("runs")).toInt());
    const int rate = 48000;
    const qint64 n = qint64(seconds * rate);

    const std::vector<float> x = syntheticSpeech(n, rate);
    audio::PeakCache cache;
    auto [buildMs, buildBest] = medianAndBestMs(runs, [&] { cache.build(x.data(), n, rate); });
    std::printf("peak cache of %.0f s at 48 kHz from memory: %.1f ms median, %.1f ms best (%zu levels, %.1f MB)\n",
                seconds, buildMs, buildBest, size_t(cache.levelCount()), double(cache.bytes()) / 1e6);

    QTemporaryDir dir;
    const QString wav = dir.filePath(QStringLiteral("hour.wav"));
    if (!writeWav16(wav, x, rate)) {
        std::fprintf(stderr, "cannot write %s\n", qPrintable(wav));
        return 1;
    }
    auto [fileMs, fileBest] = medianAndBestMs(runs, [&] {
        audio::AudioDecoder decoder(wav);
        cache.build(decoder);
    });
    std::printf("peak cache of a %.0f s 16-bit WAV (%.0f MB), decoding included: %.1f ms median, %.1f ms best\n",
                seconds, double(n * 2) / 1e6, fileMs, fileBest);

    WaveformView view;
    view.resize(1920, 160);
    view.setCache(std::make_shared<audio::PeakCache>(cache), 0.0);
    QImage image(view.size(), QImage::Format_ARGB32_Premultiplied);
    for (const double span : {seconds, 60.0, 1.0}) {
        const double from = seconds / 3.0;
        view.setTimeRange(from, from + span);
        view.render(&image);  // warm-up
        auto [ms, best] = medianAndBestMs(std::max(50, runs * 20), [&] { view.render(&image); });
        std::printf("waveform redraw 1920x160, %g s visible: %.3f ms median, %.3f ms best\n", span, ms, best);
    }
    return 0;
}
