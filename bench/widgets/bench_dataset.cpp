// The dataset panel on a data set of the paper's size: time to list and score every recording
// (pairing, loading, metrics, the table filled as results stream in) and how responsive the GUI
// stays meanwhile, measured with a QTimer heartbeat on the GUI thread: every gap between two
// beats beyond the beat's own period is time the event loop could not run (a stall).
//
// Files: <dir>/whole_test_dataset/<key>.csv and <dir>/GRUNetPack/_pred_<key>.csv, paper-shaped
// (52 PascalCase columns, 300-1,200 frames, ~35% exact zeros, float32 shortest digits; ground
// truth CRLF, predictions LF), generated once (bench/io/generated_files) or reused with --dir.
// --paper PATH also times the paper's real files (../shared/data/paper).
//
// Run (Release): QT_QPA_PLATFORM=offscreen build/release/bench/widgets/bench_dataset [--pairs 3780]
//                [--dir D] [--runs 3] [--paper ../shared/data/paper]
#include "../io/generated_files.h"

#include "widgets/dataset/dataset_model.h"
#include "widgets/dataset/dataset_panel.h"
#include "widgets/session/session.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QTemporaryDir>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <sys/resource.h>

using namespace aubs;

namespace {

constexpr int kBeatMs = 5;

struct Figures {
    qint64 totalMs = 0;        // openFolder to finished
    qint64 firstRowsMs = -1;   // openFolder to the first rows in the table
    double maxStallMs = 0;     // longest event-loop stall
    double p99StallMs = 0;
    int stallsOver50 = 0;
    int rows = 0;
    double guiCpuMs = 0;       // CPU time the GUI thread itself used meanwhile
    double processCpuMs = 0;   // all threads: on a loaded machine, CPU / workers is the idle wall time
};

double processCpuMs()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

double threadCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

Figures measure(DatasetPanel &panel, const QString &folder)
{
    Figures f;
    std::vector<double> gaps;
    QElapsedTimer clock, sinceBeat;
    QTimer beat;
    beat.setInterval(kBeatMs);
    beat.setTimerType(Qt::PreciseTimer);
    QObject::connect(&beat, &QTimer::timeout, [&] {
        gaps.push_back(std::max(0.0, double(sinceBeat.nsecsElapsed()) / 1e6 - kBeatMs));
        sinceBeat.start();
    });
    const auto rows = QObject::connect(&panel, &DatasetPanel::batchArrived, [&] {
        if (f.firstRowsMs < 0 && panel.model()->rowCount() > 0)
            f.firstRowsMs = clock.elapsed();
    });
    QEventLoop loop;
    QObject::connect(&panel, &DatasetPanel::finished, &loop, &QEventLoop::quit);
    const double cpu0 = threadCpuMs(), process0 = processCpuMs();
    clock.start();
    sinceBeat.start();
    beat.start();
    panel.openFolder(folder);  // the call itself is part of the GUI thread's time
    gaps.push_back(std::max(0.0, double(sinceBeat.nsecsElapsed()) / 1e6 - kBeatMs));
    sinceBeat.start();
    if (panel.isRunning())
        loop.exec();
    f.totalMs = clock.elapsed();
    f.guiCpuMs = threadCpuMs() - cpu0;
    f.processCpuMs = processCpuMs() - process0;
    beat.stop();
    QObject::disconnect(rows);
    std::sort(gaps.begin(), gaps.end());
    f.maxStallMs = gaps.back();
    f.p99StallMs = gaps[std::min(gaps.size() - 1, gaps.size() * 99 / 100)];
    f.stallsOver50 = int(std::count_if(gaps.begin(), gaps.end(), [](double g) { return g > 50; }));
    f.rows = panel.model()->rowCount();
    return f;
}

void print(const char *what, const Figures &f)
{
    std::printf("  %-10s %5d rows  total %6lld ms  first rows after %5lld ms  longest stall %6.1f ms  p99 %5.1f ms  "
                "stalls > 50 ms: %d  CPU: GUI thread %.0f ms, all threads %.0f ms\n",
                what, f.rows, qlonglong(f.totalMs), qlonglong(f.firstRowsMs), f.maxStallMs, f.p99StallMs, f.stallsOver50, f.guiCpuMs,
                f.processCpuMs);
}

qint64 generate(const QString &dir, int pairs)
{
    const QDir root(dir);
    root.mkpath(QStringLiteral("whole_test_dataset"));
    root.mkpath(QStringLiteral("GRUNetPack"));
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> length(300, 1200);
    const QStringList volumes{"high", "low", "normal", "muffled"};
    qint64 bytes = 0;
    for (int i = 0; i < pairs; ++i) {
        // 20 participants x 4 volumes x scripts, as the paper's keys <participant>!<volume>!<script>.
        const QString key = QStringLiteral("participant%1!%2!EMOTION100_%3").arg(i % 20, 2, 10, QLatin1Char('0')).arg(volumes[(i / 20) % 4]).arg(i, 4, 10, QLatin1Char('0'));
        const int frames = length(rng);
        for (const auto &[path, crlf] : {std::pair{root.filePath("whole_test_dataset/" + key + ".csv"), true},
                                         std::pair{root.filePath("GRUNetPack/_pred_" + key + ".csv"), false}}) {
            QFile f(path);
            const QByteArray text = bench::paperCsv(frames, rng, crlf);
            if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size())
                qFatal("cannot write %s", qPrintable(path));
            bytes += text.size();
        }
    }
    return bytes;
}

}  // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addOption({QStringLiteral("pairs"), QStringLiteral("Recordings to generate."), QStringLiteral("N"), QStringLiteral("3780")});
    parser.addOption({QStringLiteral("dir"), QStringLiteral("Write (or reuse) the files here."), QStringLiteral("DIR")});
    parser.addOption({QStringLiteral("runs"), QStringLiteral("Loads to time."), QStringLiteral("N"), QStringLiteral("3")});
    parser.addOption({QStringLiteral("paper"), QStringLiteral("Also time this folder (the paper's files)."), QStringLiteral("DIR")});
    parser.addOption({QStringLiteral("jobs"), QStringLiteral("Worker threads of the panel (default: one per core)."), QStringLiteral("N"), QStringLiteral("0")});
    parser.process(app);
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
    const int pairs = parser.value(QStringLiteral("pairs")).toInt();
    QTemporaryDir tmp;
    const QString dir = parser.isSet(QStringLiteral("dir")) ? parser.value(QStringLiteral("dir")) : tmp.path();
    if (!QDir(dir).exists(QStringLiteral("whole_test_dataset"))) {
        QElapsedTimer t;
        t.start();
        const qint64 bytes = generate(dir, pairs);
        std::printf("generated %d pairs, %.1f MB, in %.1f s\n", pairs, double(bytes) / 1e6, double(t.elapsed()) / 1e3);
    }

    Session session;
    DatasetPanel panel(session);
    panel.setJobs(parser.value(QStringLiteral("jobs")).toInt());
    panel.resize(1400, 900);
    panel.show();
    app.processEvents();
    std::printf("bench_dataset: dataset panel, %d worker threads, %d ms heartbeat on the GUI thread\n",
                panel.jobs(), kBeatMs);
    for (int run = 0; run < parser.value(QStringLiteral("runs")).toInt(); ++run)
        print("generated", measure(panel, dir));
    if (parser.isSet(QStringLiteral("paper")))
        for (int run = 0; run < 3; ++run)
            print("paper", measure(panel, parser.value(QStringLiteral("paper"))));
    return 0;
}
