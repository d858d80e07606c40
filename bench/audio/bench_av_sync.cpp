// A/V sync over a long file: a click per second for --seconds (default 600: 10 minutes) played by
// AudioPlayer slaved to the clock through a private PulseAudio, the sink's monitor recorded
// (tests/audio/av_sync_measure.h explains the measurement). Prints the error of the clicks
// (positive: the sound comes late), its spread and its drift per minute.
//   build/release/bench/audio/bench_av_sync [--seconds 600]

#include "tests/audio/av_sync_measure.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <algorithm>
#include <cstdio>

int main(int argc, char **argv)
{
    aubs::test::SoundServer server;
    const bool started = server.start();  // before QCoreApplication touches Qt Multimedia
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("seconds"), QStringLiteral("Length (default 600)."), QStringLiteral("s"),
                      QStringLiteral("600")});
    parser.addHelpOption();
    parser.process(app);
    if (!started) {
        std::fprintf(stderr, "no sound server: %s\n", qPrintable(server.error()));
        return 1;
    }
    const double seconds = parser.value(QStringLiteral("seconds")).toDouble();
    const aubs::test::SyncResult r = aubs::test::measureSync(server, seconds);
    if (!r.error.isEmpty()) {
        std::fprintf(stderr, "%s\n", qPrintable(r.error));
        return 1;
    }
    std::vector<double> sorted = r.clickError;
    std::sort(sorted.begin(), sorted.end());
    const auto at = [&](double q) { return sorted[size_t(q * double(sorted.size() - 1) + 0.5)] * 1000.0; };
    const size_t half = r.clickError.size() / 2;
    double first = 0, last = 0;
    for (size_t k = 0; k < half; ++k) {
        first += r.clickError[k];
        last += r.clickError[half + k];
    }
    std::printf("A/V sync, %zu clicks over %.0f s: error %.1f ms mean, %.1f min, %.1f median, %.1f p95, %.1f max "
                "(|max| %.1f ms); drift %.3f ms/min (first half mean %.1f ms, second half %.1f ms)\n",
                r.clickError.size(), seconds, r.mean() * 1000.0, at(0.0), at(0.5), at(0.95), at(1.0),
                r.maxAbs() * 1000.0, r.driftPerMinute() * 1000.0, first / double(half) * 1000.0,
                last / double(half) * 1000.0);
    return 0;
}
