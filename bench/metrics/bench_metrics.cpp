// Metrics over 750 generated pairs of the paper's shape (300-1,200 frames x 52 blend shapes,
// ground truth with CRLF as in the paper's repository, predictions with LF), loading included:
// pairing, reading both CSVs, aligning, scoring and summarising with a 2000-resample bootstrap.
// Target: at most 1 s on the 2-core development VM. Prints the best and median of 5 runs.
//
// Also times the report of the same run (HTML and data folder, with the SHA-256 of every input;
// target: at most 10 s), and, to show where the time goes, reading the files alone.
//
// Usage: bench_metrics [pairs=750] [jobs=cores] [keep-dir]   (keep-dir: write the files there and
// keep them, e.g. to time `aubs report` with its PDF on the same data)

#include "core/io/format.h"
#include "core/metrics/metrics_run.h"
#include "core/report/metrics_report.h"
#include "core/report/report_files.h"
#include "core/model/vocabulary.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QThread>
#include <algorithm>
#include <cstdio>
#include <random>
#include <sys/resource.h>

using namespace aubs;
using namespace aubs::metrics;

namespace {

void writePair(const QString &gtPath, const QString &predPath, int frames, std::mt19937 &rng)
{
    std::uniform_real_distribution<float> u(0.f, 1.f);
    QStringList header;
    for (const QString &n : vocab::arkitLiveLinkOrder())
        header << vocab::liveLinkName(n);
    QByteArray gt = header.join(',').toUtf8() + "\r\n", pred = header.join(',').toUtf8() + "\n";
    char buf[32];
    for (int i = 0; i < frames; ++i) {
        for (int c = 0; c < 52; ++c) {
            // Like the real files: many exact zeros, the rest written with float32's shortest digits.
            const float t = u(rng) < 0.4f ? 0.f : 0.3f * u(rng);
            const float p = std::max(0.f, t + 0.05f * (u(rng) - 0.5f));
            const char *sep = c ? "," : "";
            gt += sep;
            pred += sep;
            gt += t == 0 ? QByteArray("0.0") : QByteArray(buf, std::snprintf(buf, sizeof buf, "%.8g", double(t)));
            pred += p == 0 ? QByteArray("0.0") : QByteArray(buf, std::snprintf(buf, sizeof buf, "%.8g", double(p)));
        }
        gt += "\r\n";
        pred += "\n";
    }
    QFile g(gtPath), p(predPath);
    if (!g.open(QIODevice::WriteOnly) || !p.open(QIODevice::WriteOnly))
        qFatal("cannot write the benchmark files");
    g.write(gt);
    p.write(pred);
}

// User + system CPU seconds of this process so far: with other builds sharing the two cores, wall
// time overstates the cost; CPU time / jobs is what an idle machine would take.
double cpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const int pairs = argc > 1 ? std::atoi(argv[1]) : 750;
    const int jobs = argc > 2 ? std::atoi(argv[2]) : QThread::idealThreadCount();
    QTemporaryDir tmp;
    const QDir dir(argc > 3 ? QString::fromLocal8Bit(argv[3]) : tmp.path());
    QDir().mkpath(dir.path());
    QDir(dir.path()).mkdir(QStringLiteral("gt"));
    QDir(dir.path()).mkdir(QStringLiteral("pred"));
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> length(300, 1200);
    qint64 frames = 0, bytes = 0;
    for (int i = 0; i < pairs; ++i) {
        const QString key = QStringLiteral("P%1!%2!EMOTION100_%3").arg(i % 9).arg(QStringList{"high", "low", "normal", "muffled"}[i % 4]).arg(i, 3, 10, QLatin1Char('0'));
        const int n = length(rng);
        frames += n;
        const QString g = dir.filePath("gt/" + key + ".csv"), p = dir.filePath("pred/_pred_" + key + ".csv");
        writePair(g, p, n, rng);
        bytes += QFileInfo(g).size() + QFileInfo(p).size();
    }
    MetricsRequest request;
    request.pairing.groundTruthPath = dir.filePath(QStringLiteral("gt"));
    request.pairing.predictions = {{QStringLiteral("pred"), dir.filePath(QStringLiteral("pred")), {}}};
    std::vector<double> ms, cpu;
    MetricsRun last;
    for (int run = 0; run < 5; ++run) {
        QElapsedTimer t;
        t.start();
        const double c0 = cpuSeconds();
        RunControl control;
        control.jobs = jobs;
        last = runMetrics(request, control);
        ms.push_back(double(t.nsecsElapsed()) / 1e6);
        cpu.push_back((cpuSeconds() - c0) * 1e3);
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    std::printf("bench_metrics: %d pairs, %lld frames, %.1f MB of CSV, %d jobs\n", pairs, qlonglong(frames), bytes / 1e6, jobs);
    std::printf("  metrics incl. loading: best %.0f ms, median %.0f ms (target <= 1000 ms); %d recordings scored, mean RMSE %.4f\n",
                ms.front(), ms[ms.size() / 2], int(last.result.recordings.size()), last.summaries.front().all.mean.rmse);
    std::printf("  CPU time: best %.0f ms, median %.0f ms (wall on an idle machine ~ CPU / jobs)\n", cpu.front(),
                cpu[cpu.size() / 2]);

    // Reading alone, one thread: the share of the total that is file parsing.
    const double r0 = cpuSeconds();
    for (const auto &m : last.result.recordings) {
        readTrack(m.groundTruthPath);
        readTrack(m.predictionPath);
    }
    std::printf("  of which reading the %d CSV files (aubs::readTrack): %.0f ms CPU\n", 2 * pairs, (cpuSeconds() - r0) * 1e3);

    std::vector<double> rms, rcpu;
    for (int run = 0; run < 3; ++run) {
        QElapsedTimer t;
        t.start();
        const double c0 = cpuSeconds();
        report::ReportOptions options;
        options.jobs = jobs;
        const report::ReportContent content = report::buildMetricsReport(request, last, options);
        report::writeReportFiles(dir.filePath(QStringLiteral("report.html")), content, last, options, {});
        rms.push_back(double(t.nsecsElapsed()) / 1e6);
        rcpu.push_back((cpuSeconds() - c0) * 1e3);
    }
    std::sort(rms.begin(), rms.end());
    std::sort(rcpu.begin(), rcpu.end());
    std::printf("  report (HTML + data folder + SHA-256 of %d files) after the metrics: best %.0f ms, median %.0f ms (target <= 10000 ms)\n",
                2 * pairs, rms.front(), rms[rms.size() / 2]);
    std::printf("  report CPU time: best %.0f ms, median %.0f ms\n", rcpu.front(), rcpu[rcpu.size() / 2]);
    return last.result.recordings.size() == size_t(pairs) ? 0 : 1;
}
