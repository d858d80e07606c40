// bench_align_lag: the paper's lag table for a generated data set of the paper's size (3,750
// recordings of 300 to 1,200 frames), including pairing and reading the files, and the paper's
// lag computation side by side with the SciPy implementation on the same signals.
//
//   bench_align_lag [--recordings 3750] [--jobs 2] [--python /usr/bin/python3] [--repeat 3]
//                   [--other-columns values|zero] [--data DIR] [--table-only]
//
// Files are written in the paper's layout into a temporary folder: OpenFace CSVs as
// FeatureExtraction -aus writes them (frame, face_id, timestamp, confidence, success, 17 AU
// intensities, 18 presences; ", " separator, 2 decimals) and Live Link Face CSVs (Timecode,
// BlendShapeCount and 61 values with the app's 10 decimals). The blend shapes other than JawOpen
// hold random values (as a capture has: ~800 bytes a row) or, with --other-columns zero, "0"
// (what parsing costs when the other columns are nearly free).

#include "core/align/cross_correlation.h"
#include "core/align/lag_estimator.h"
#include "core/align/lag_table.h"
#include "core/model/vocabulary.h"
#include "bench/peer_process.h"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <thread>

using namespace aubs;
using namespace aubs::align;

namespace {

struct Take {
    QString participant, volume, script;
    std::vector<float> au26, jaw;  // as written (2 and 10 decimals), as the readers store them
};

std::vector<float> jawCurve(std::mt19937 &rng, int n)
{
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> y(size_t(n), 0.03);
    for (int k = 0; k < n * 2 / 60 + 2; ++k) {
        const double c = u(rng) * n, w = 3 + 9 * u(rng), h = 0.15 + 0.55 * u(rng);
        const int lo = std::max(0, int(c - 5 * w)), hi = std::min(n, int(c + 5 * w));
        for (int i = lo; i < hi; ++i)
            y[size_t(i)] += h * std::exp(-0.5 * std::pow((i - c) / w, 2));
    }
    std::vector<float> out(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        out[size_t(i)] = float(std::round(std::min(1.0, y[size_t(i)]) * 1e10) / 1e10);
    return out;
}

std::vector<Take> generate(int count)
{
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> frames(300, 1200), lead(17, 33);
    std::normal_distribution<double> noise(0, 0.05);
    const char *volumes[] = {"high", "low", "normal", "muffled"};
    std::vector<Take> out;
    for (int i = 0; i < count; ++i) {
        Take r;
        r.participant = QStringLiteral("p%1").arg(i / 420, 2, 10, QLatin1Char('0'));
        r.volume = QString::fromLatin1(volumes[(i / 105) % 4]);
        r.script = i % 105 < 100 ? QStringLiteral("EMOTION100_%1").arg(i % 105 + 1, 3, 10, QLatin1Char('0'))
                                 : QStringLiteral("vowel_%1").arg(i % 105 - 100);
        const int m = frames(rng), d = lead(rng);
        r.jaw = jawCurve(rng, m);
        // The video runs at ~58 fps and starts d ARKit frames later.
        const int n = int((m - d) * 58.0 / 60.0);
        for (int j = 0; j < n; ++j) {
            const double t = d + j * 60.0 / 58.0;
            const int k = std::min(int(t), m - 2);
            const double v = r.jaw[size_t(k)] + (r.jaw[size_t(k) + 1] - r.jaw[size_t(k)]) * (t - k);
            r.au26.push_back(float(std::round(std::clamp(5 * v + noise(rng), 0.0, 5.0) * 100) / 100));
        }
        out.push_back(std::move(r));
    }
    return out;
}

QByteArray fixed(double v, int decimals)
{
    return QByteArray::number(v, 'f', decimals);
}

void writeFiles(const QString &root, const std::vector<Take> &recs, bool otherValues)
{
    const QStringList aus = vocab::openFaceIntensityAus(), presence = vocab::openFacePresenceAus();
    QStringList llf;
    for (const QString &n : vocab::arkitLiveLinkOrder() + vocab::rotationChannels())
        llf << vocab::liveLinkName(n);
    const int jawColumn = int(llf.indexOf(QStringLiteral("JawOpen")));
    QByteArray ofHeader = "frame, face_id, timestamp, confidence, success";
    for (const QString &a : aus + presence)
        ofHeader += ", " + a.toLatin1();
    const QByteArray llfHeader = "Timecode,BlendShapeCount," + llf.join(QLatin1Char(',')).toLatin1() + '\n';
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    QDir().mkpath(root + QStringLiteral("/openface"));
    for (const Take &r : recs) {
        QByteArray of = ofHeader + '\n';
        for (size_t i = 0; i < r.au26.size(); ++i) {
            of += QByteArray::number(qulonglong(i + 1)) + ", 0, " + fixed(i / 58.0, 3) + ", 0.98, 1";
            for (int a = 0; a < aus.size(); ++a)
                of += ", " + (a == 15 ? fixed(r.au26[i], 2) : fixed(1.5 * u(rng) * u(rng), 2));
            for (int a = 0; a < presence.size(); ++a)
                of += u(rng) > 0.5 ? ", 1.0" : ", 0.0";
            of += '\n';
        }
        QFile f(QStringLiteral("%1/openface/%2!%3!%4!10-00-00-00.csv").arg(root, r.participant, r.volume, r.script));
        f.open(QIODevice::WriteOnly);
        f.write(of);

        QByteArray bs = llfHeader;
        for (size_t i = 0; i < r.jaw.size(); ++i) {
            const double frames = 3600.0 * 60 + double(i);  // a 60 fps timecode from 01:00:00:00
            const int whole = int(frames);
            bs += QStringLiteral("%1:%2:%3:%4.000,61")
                      .arg(whole / 216000, 2, 10, QLatin1Char('0'))
                      .arg(whole / 3600 % 60, 2, 10, QLatin1Char('0'))
                      .arg(whole / 60 % 60, 2, 10, QLatin1Char('0'))
                      .arg(whole % 60, 2, 10, QLatin1Char('0'))
                      .toLatin1();
            for (int c = 0; c < llf.size(); ++c)
                bs += ',' + (c == jawColumn ? fixed(r.jaw[i], 10)
                                            : otherValues ? fixed(c < 52 ? 0.3 * u(rng) * u(rng) : 0.0, 10) : QByteArray("0"));
            bs += '\n';
        }
        const QString dir = QStringLiteral("%1/arkit/%2/csv_whole/individual").arg(root, r.participant);
        QDir().mkpath(dir);
        QFile g(QStringLiteral("%1/%2_%3_%4_%5_whole.csv")
                    .arg(dir, r.participant, r.script.startsWith(QLatin1String("vowel")) ? QStringLiteral("vowel") : QStringLiteral("ita"),
                         r.volume, r.script));
        g.open(QIODevice::WriteOnly);
        g.write(bs);
    }
}

void writeSignals(const QString &path, const std::vector<Take> &recs)
{
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    for (const Take &r : recs) {
        const qint32 nm[2] = {qint32(r.au26.size()), qint32(r.jaw.size())};
        f.write(reinterpret_cast<const char *>(nm), sizeof nm);
        f.write(reinterpret_cast<const char *>(r.au26.data()), qint64(r.au26.size() * sizeof(float)));
        f.write(reinterpret_cast<const char *>(r.jaw.data()), qint64(r.jaw.size() * sizeof(float)));
    }
}

// The paper's computation on all signals with `jobs` threads; results in input order.
std::vector<LagEstimate> paperOnSignals(const std::vector<Take> &recs, int jobs)
{
    std::vector<LagEstimate> out(recs.size());
    std::atomic<size_t> next{0};
    const LagOptions options = paperPreset();
    auto work = [&] {
        std::vector<double> a, b;
        for (size_t i; (i = next.fetch_add(1)) < recs.size();) {
            a.assign(recs[i].au26.begin(), recs[i].au26.end());
            for (double &v : a)
                v /= 5;
            b.assign(recs[i].jaw.begin(), recs[i].jaw.end());
            out[i] = estimateLagOnSignals({a}, {b}, 60.0, options);
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < jobs; ++t)
        pool.emplace_back(work);
    work();
    for (auto &t : pool)
        t.join();
    return out;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Direct sum against DFT for square sizes: where the crossover lies (cross_correlation.cpp's
// kDirectWorkLimit is set from this).
void correlationCrossover()
{
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    std::printf("full correlation, n = m: direct vs DFT (microseconds per call)\n");
    for (int n : {100, 200, 250, 300, 350, 400, 600, 1200}) {
        std::vector<double> a(static_cast<size_t>(n)), b(static_cast<size_t>(n));
        for (double &v : a) v = g(rng);
        for (double &v : b) v = g(rng);
        double us[2];
        int k = 0;
        for (CorrelationMethod m : {CorrelationMethod::Direct, CorrelationMethod::Dft}) {
            const int reps = std::max(20, 4000000 / (n * n));
            QElapsedTimer t;
            t.start();
            double sink = 0;
            for (int r = 0; r < reps; ++r)
                sink += correlateFull(a, b, m)[size_t(n)];
            us[k++] = t.nsecsElapsed() / 1e3 / reps + 0 * sink;
        }
        std::printf("  %5d: %8.1f  %8.1f\n", n, us[0], us[1]);
    }
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    auto option = [&](const QString &name, const QString &fallback) {
        const qsizetype i = args.indexOf(name);
        return i >= 0 && i + 1 < args.size() ? args[i + 1] : fallback;
    };
    const int count = option(QStringLiteral("--recordings"), QStringLiteral("3750")).toInt();
    const int jobs = option(QStringLiteral("--jobs"), QString::number(QThread::idealThreadCount())).toInt();
    const int repeat = option(QStringLiteral("--repeat"), QStringLiteral("3")).toInt();
    const QString python = option(QStringLiteral("--python"), QStringLiteral("/usr/bin/python3"));

    correlationCrossover();
    const std::vector<Take> recs = generate(count);
    // --data DIR keeps the generated files in DIR and reuses them on the next run (writing 2.8 GB
    // takes longer than the measurement).
    QTemporaryDir tmpDir;
    const QString dataDir = option(QStringLiteral("--data"), QString());
    const QDir root(dataDir.isEmpty() ? tmpDir.path() : dataDir);
    const bool otherValues = option(QStringLiteral("--other-columns"), QStringLiteral("values")) != QLatin1String("zero");
    if (!QFileInfo::exists(root.filePath(QStringLiteral("complete"))) || dataDir.isEmpty()) {
        writeFiles(root.path(), recs, otherValues);
        QFile(root.filePath(QStringLiteral("complete"))).open(QIODevice::WriteOnly);
    }
    qint64 bytes = 0, frames = 0;
    for (const Take &r : recs)
        frames += qint64(r.jaw.size() + r.au26.size());
    QDirIterator it(root.path(), QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
        bytes += QFileInfo(it.next()).size();
    std::printf("data set: %d recordings, %lld frames, %.1f MB of CSV (%s)\n", count, qlonglong(frames), bytes / 1e6,
                qPrintable(root.path()));

    // 1. The lag table from the files: pairing, reading, lag, table text.
    // Wall seconds, and CPU seconds of the whole process (what the work costs when other
    // programs share the cores: the wall time then depends on the load).
    std::vector<double> tableTimes, tableCpu;
    size_t rowsOk = 0;
    for (int r = 0; r < repeat; ++r) {
        QElapsedTimer t;
        t.start();
        const std::clock_t c0 = std::clock();
        const Pairing p = pairLagFiles(root.path() + QStringLiteral("/openface"), root.path() + QStringLiteral("/arkit"),
                                       KeyPattern::paper(), paperArkitKeyPattern());
        LagBatchOptions o;
        o.jobs = jobs;
        const std::vector<LagRow> rows = computeLagTable(p.pairs, o);
        writeLagTable(root.filePath(QStringLiteral("lag.csv")), rows);
        tableTimes.push_back(t.nsecsElapsed() / 1e9);
        tableCpu.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
        rowsOk = size_t(std::count_if(rows.begin(), rows.end(), [](const LagRow &x) { return x.error.isEmpty(); }));
        if (r == 0)
            for (const LagRow &x : rows)
                if (!x.error.isEmpty()) {
                    std::printf("error: %s\n", qPrintable(x.error));
                    break;
                }
    }
    std::printf("lag table from files (%d jobs): median %.3f s wall, best %.3f s, over %d runs; %.3f CPU s; %zu rows\n",
                jobs, median(tableTimes), *std::min_element(tableTimes.begin(), tableTimes.end()), repeat,
                median(tableCpu), rowsOk);

    if (args.contains(QStringLiteral("--table-only")))
        return 0;

    // 2. The computation alone, on the signals in memory.
    std::vector<double> one, oneCpu, many;
    std::vector<LagEstimate> mine;
    for (int r = 0; r < repeat; ++r) {
        QElapsedTimer t;
        t.start();
        const std::clock_t c0 = std::clock();
        mine = paperOnSignals(recs, 1);
        one.push_back(t.nsecsElapsed() / 1e9);
        oneCpu.push_back(double(std::clock() - c0) / CLOCKS_PER_SEC);
        t.restart();
        paperOnSignals(recs, jobs);
        many.push_back(t.nsecsElapsed() / 1e9);
    }
    std::printf("paper lag computation: median %.3f s wall (%.3f CPU s) on 1 thread, %.3f s wall on %d\n", median(one),
                median(oneCpu), median(many), jobs);

    // 3. SciPy on the same signals, same process run.
    const QString signalPath = root.filePath(QStringLiteral("signals.bin"));
    writeSignals(signalPath, recs);
    QProcess py;
    py.setProcessEnvironment(bench::peerEnvironment());
    py.start(python, {QStringLiteral(AUBS_SOURCE_DIR "/tools/align/bench_lag_scipy.py"), signalPath});
    if (!py.waitForFinished(600000) || py.exitCode() != 0) {
        std::printf("SciPy peer failed (%s): %s\n", qPrintable(python), py.readAllStandardError().constData());
        return 1;
    }
    const QJsonObject s = QJsonDocument::fromJson(py.readAllStandardOutput()).object();
    const double scipy = s[QStringLiteral("seconds")].toDouble(), scipyCpu = s[QStringLiteral("cpu_seconds")].toDouble();
    const QJsonArray lags = s[QStringLiteral("max_lag")].toArray(), corrs = s[QStringLiteral("max_corr")].toArray();
    int sameLag = 0;
    double worst = 0;
    for (size_t i = 0; i < mine.size(); ++i) {
        sameLag += lags[qsizetype(i)].toInt() == mine[i].maxLag ? 1 : 0;
        const double c = corrs[qsizetype(i)].toDouble();
        worst = std::max(worst, std::abs(mine[i].maxCorr - c) / std::abs(c));
    }
    std::printf("SciPy (pandas + scipy.signal, as the notebook): %.3f s wall (%.3f CPU s) on 1 thread\n", scipy, scipyCpu);
    bench::printPeerBlas("SciPy", s);
    std::printf("speed-up on 1 thread: %.1fx wall, %.1fx CPU; identical max_lag %d/%zu, max_corr relative difference <= %.2g\n",
                scipy / median(one), scipyCpu / median(oneCpu), sameLag, mine.size(), worst);
    return sameLag == int(mine.size()) && worst <= 1e-9 ? 0 : 1;
}
