// bench_io: parsing throughput of every reader (MB/s, one thread) and the time to load a test
// set of the paper's shape (750 ground-truth + 750 prediction CSVs of 300 to 1,200 rows x 52)
// with the batch loader, side by side with pandas.read_csv on the same files.
//
// Usage: bench_io [--quick] [--python /usr/bin/python3]
//   --quick: a tenth of the sizes, for a smoke run. Build in Release (see docs/io.md).

#include "core/io/batch_loader.h"
#include "core/io/format.h"
#include "generated_files.h"
#include "bench/peer_process.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <cstdio>
#include <ctime>
#include <functional>

using namespace aubs;

namespace {

// The machine is shared (2 cores, up to 7 workers building): wall time measures the load as much
// as the code, so each figure is also given in CPU seconds of this process, which is what "per
// core" means and what an idle machine's wall time would be for one thread.
double cpuSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct Timing {
    double wall = 1e30;
    double cpu = 1e30;
};

// The best of repeats runs, separately for wall and CPU time.
Timing best(int repeats, const std::function<void()> &f)
{
    Timing t;
    for (int i = 0; i < repeats; ++i) {
        QElapsedTimer timer;
        const double cpu0 = cpuSeconds();
        timer.start();
        f();
        t.wall = std::min(t.wall, timer.nsecsElapsed() * 1e-9);
        t.cpu = std::min(t.cpu, cpuSeconds() - cpu0);
    }
    return t;
}

struct Case {
    const char *name;
    Format format;
    std::function<QByteArray(std::mt19937 &)> make;
};

void throughput(double scale)
{
    std::mt19937 rng(42);
    const int n = int(scale * 10);
    const std::vector<Case> cases = {
        {"openface (, )", Format::OpenFace, [&](std::mt19937 &r) { return bench::openFaceCsv(12000 * n, r); }},
        {"livelinkface", Format::LiveLinkFace, [&](std::mt19937 &r) { return bench::liveLinkFaceCsv(4000 * n, r); }},
        {"plain (paper)", Format::PlainBlendShapes, [&](std::mt19937 &r) { return bench::paperCsv(6000 * n, r, true); }},
        {"mediapipe-csv", Format::MediaPipeCsv, [&](std::mt19937 &r) { return bench::mediaPipeCsv(5000 * n, r); }},
        {"emotalk-npy", Format::EmoTalkNpy, [&](std::mt19937 &r) { return bench::emoTalkNpy(15000 * n, r); }},
        {"mediapipe-json", Format::MediaPipeJson, [&](std::mt19937 &r) { return bench::mediaPipeJson(300 * n, r); }},
        {"audio2face-json", Format::Audio2FaceJson, [&](std::mt19937 &r) { return bench::audio2FaceJson(1000 * n, r); }},
    };
    std::printf("%-18s %8s %9s %14s %14s\n", "reader (1 thread)", "MB", "rows", "MB/s (CPU s)", "MB/s (wall)");
    for (const Case &c : cases) {
        const QByteArray bytes = c.make(rng);
        int rows = 0;
        const Timing t = best(5, [&] { rows = parseTrack(bytes, QStringLiteral("bench"), c.format).sampleCount(); });
        std::printf("%-18s %8.1f %9d %14.0f %14.0f\n", c.name, bytes.size() / 1e6, rows, bytes.size() / 1e6 / t.cpu,
                    bytes.size() / 1e6 / t.wall);
    }
}

QStringList writePaperSet(const QString &dir, int pairs, qint64 &bytes)
{
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> rowsOf(300, 1200);
    QStringList paths;
    bytes = 0;
    for (int i = 0; i < pairs; ++i) {
        const int rows = rowsOf(rng);
        const QString key = QStringLiteral("p%1!normal!EMOTION100_%2").arg(i % 9).arg(i, 3, 10, QLatin1Char('0'));
        // Ground truth with CRLF like the repository's, predictions with LF; same rows in a pair.
        for (const auto &[name, crlf] : {std::pair{key + QStringLiteral(".csv"), true},
                                         std::pair{QStringLiteral("_pred_") + key + QStringLiteral(".csv"), false}}) {
            const QByteArray csv = bench::paperCsv(rows, rng, crlf);
            QFile f(QDir(dir).filePath(name));
            if (!f.open(QIODevice::WriteOnly) || f.write(csv) != csv.size())
                qFatal("cannot write %s", qPrintable(f.fileName()));
            bytes += csv.size();
            paths << f.fileName();
        }
    }
    return paths;
}

QByteArray loadAverage()
{
    QFile f(QStringLiteral("/proc/loadavg"));
    return f.open(QIODevice::ReadOnly) ? f.readAll().trimmed() : QByteArray("unknown");
}

QString pythonPath(const QStringList &args)
{
    const qsizetype i = args.indexOf(QStringLiteral("--python"));
    if (i >= 0 && i + 1 < args.size())
        return args[i + 1];
    // Debian's interpreter has python3-pandas; a pyenv shim earlier in PATH may not.
    return QFileInfo::exists(QStringLiteral("/usr/bin/python3")) ? QStringLiteral("/usr/bin/python3") : QStringLiteral("python3");
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const bool quick = args.contains(QStringLiteral("--quick"));
    throughput(quick ? 0.1 : 1.0);

    const int pairs = quick ? 75 : 750;
    QTemporaryDir dir;
    qint64 bytes = 0;
    const QStringList paths = writePaperSet(dir.path(), pairs, bytes);
    qint64 rows = 0;
    const auto load = [&](int jobs) {
        BatchLoadOptions o;
        o.jobs = jobs;
        rows = 0;
        for (const LoadedTrack &t : loadTracks(paths, o)) {
            if (!t.ok())
                qFatal("%s", t.error ? t.error->what() : "cancelled");
            rows += t.track->sampleCount();
        }
    };
    const Timing one = best(3, [&] { load(1); });
    const Timing two = best(3, [&] { load(2); });
    std::printf("\npaper-shaped set: %lld files, %lld rows, %.1f MB (generated in %s)\n", qlonglong(paths.size()),
                qlonglong(rows), bytes / 1e6, qPrintable(dir.path()));
    std::printf("(load average now: %s)\n", loadAverage().constData());

    QProcess py;
    py.setProcessEnvironment(bench::peerEnvironment());
    const QString script = QStringLiteral(AUBS_SOURCE_DIR "/tools/io/pandas_load.py");
    py.start(pythonPath(args), {script, dir.path()});
    Timing pandas{0, 0};
    if (py.waitForFinished(600000) && py.exitCode() == 0) {
        const QJsonObject o = QJsonDocument::fromJson(py.readAllStandardOutput()).object();
        pandas = {o.value(QStringLiteral("seconds")).toDouble(), o.value(QStringLiteral("cpu_seconds")).toDouble()};
        bench::printPeerBlas("pandas", o);
        if (o.value(QStringLiteral("rows")).toInteger() != rows)
            std::printf("warning: pandas read %lld rows, aubs %lld\n", o.value(QStringLiteral("rows")).toInteger(), qlonglong(rows));
    } else {
        std::printf("pandas run failed: %s\n", py.readAllStandardError().constData());
    }
    std::printf("%-30s %8s %8s %12s %12s\n", "loader", "wall s", "CPU s", "x pandas", "x pandas");
    std::printf("%-30s %8s %8s %12s %12s\n", "", "", "", "(wall)", "(CPU)");
    const auto line = [&](const char *name, const Timing &t) {
        std::printf("%-30s %8.3f %8.3f %12.1f %12.1f\n", name, t.wall, t.cpu, pandas.wall > 0 ? pandas.wall / t.wall : 0.0,
                    pandas.cpu > 0 ? pandas.cpu / t.cpu : 0.0);
    };
    line("aubs loadTracks, 1 thread", one);
    line("aubs loadTracks, 2 threads", two);
    if (pandas.wall > 0)
        line("pandas.read_csv (1 process)", pandas);
    return 0;
}
