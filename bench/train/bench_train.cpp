// bench_train: one training epoch of GRUNetPack as the paper trains it (H = 256, batch 8, 2,625
// sequences of the paper's lengths, ~1.26 M frames, RMSE summed per batch, Adam) through
// core/train and, side by side in the same run, through PyTorch (tools/train/bench_torch_training.py,
// the same sequences, the same thread count, OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset for it):
// the padded batch with the loss masked to each length (PyTorch's fastest CPU form, identical
// gradients) and the paper's packed sequences. The slow PyTorch forms run a fraction of the
// epoch, extrapolated (said in the output). Also the machine's peak FLOP rate (a big Eigen GEMM
// per thread) and the load average before and after. Target: >= 5x the padded form.
//
//   bench_train [--threads 2] [--hidden 256] [--batch 8] [--sequences 2625] [--fraction 1]
//               [--torch-fraction 0.03] [--packed-fraction 0.003] [--python /usr/bin/python3] [--no-torch]

#include "core/train/training_run.h"
#include "peak_gemm.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <random>

using namespace aubs;
using namespace aubs::train;

namespace {

// The paper's training split's shape: lengths between 300 and 660 frames (mean ~480).
std::vector<TrainingSequence> paperShapedSet(int count, quint64 seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> length(300, 660);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    std::vector<TrainingSequence> set;
    set.reserve(size_t(count));
    for (int i = 0; i < count; ++i) {
        const int T = length(rng);
        TrainingSequence s{infer::FrameMatrix(17, T), infer::FrameMatrix(52, T)};
        for (Eigen::Index k = 0; k < s.input.size(); ++k)
            s.input.data()[k] = value(rng);
        for (Eigen::Index k = 0; k < s.target.size(); ++k)
            s.target.data()[k] = 0.5f * value(rng);
        set.push_back(std::move(s));
    }
    return set;
}

QString loadAverage()
{
    QFile f(QStringLiteral("/proc/loadavg"));
    return f.open(QIODevice::ReadOnly) ? QString::fromLatin1(f.readAll()).section(QLatin1Char(' '), 0, 2) : QStringLiteral("?");
}

// FLOP of one training frame: forward W_ih x, W_hh h, linear; backward dW_lin, dh through the
// linear layer, dh_{t-1} through W_hh, dW_hh, dW_ih (elementwise work not counted).
double flopPerFrame(double H)
{
    const double I = 17, O = 52;
    return 2 * (3 * H * I + 3 * H * H + O * H) + 2 * (2 * O * H + 2 * 3 * H * H + 3 * H * I);
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addHelpOption();
    auto option = [&](const char *name, const char *help, const char *value) {
        parser.addOption({QLatin1String(name), QLatin1String(help), QStringLiteral("V"), QLatin1String(value)});
    };
    option("threads", "Threads, both sides.", "2");
    option("hidden", "Hidden size.", "256");
    option("batch", "Batch size.", "8");
    option("sequences", "Training sequences.", "2625");
    option("fraction", "Fraction of the epoch aubs runs (then extrapolated).", "1");
    option("torch-fraction", "Fraction of the epoch PyTorch's padded form runs.", "0.03");
    option("packed-fraction", "Fraction of the epoch PyTorch's packed form runs (at least one batch).", "0.003");
    option("python", "Python with torch.", "/usr/bin/python3");
    parser.addOption({QStringLiteral("no-torch"), QStringLiteral("Skip PyTorch.")});
    parser.process(app);
    const int threads = parser.value(QStringLiteral("threads")).toInt();
    const int hidden = parser.value(QStringLiteral("hidden")).toInt();
    const int batch = parser.value(QStringLiteral("batch")).toInt();
    const int count = parser.value(QStringLiteral("sequences")).toInt();
    const double fraction = parser.value(QStringLiteral("fraction")).toDouble();

    const auto train = paperShapedSet(count, 1);
    const std::vector<TrainingSequence> validation(train.begin(), train.begin() + 1);
    qint64 frames = 0;
    for (const auto &s : train)
        frames += s.input.cols();
    const double tflop = flopPerFrame(hidden) * double(frames) * 1e-12;
    std::printf("training set: %d sequences, %lld frames (float32, held once: %.0f MB); %.2f TFLOP per epoch\n", count,
                qlonglong(frames), double(frames) * 69 * 4 / 1e6, tflop);
    std::printf("load average before: %s\n", qPrintable(loadAverage()));

    QJsonObject torch;
    if (!parser.isSet(QStringLiteral("no-torch"))) {
        QTemporaryDir dir;
        QFile lengths(dir.filePath(QStringLiteral("lengths.txt"))), data(dir.filePath(QStringLiteral("frames.f32")));
        if (!lengths.open(QIODevice::WriteOnly) || !data.open(QIODevice::WriteOnly))
            qFatal("cannot write the sequences for PyTorch into %s", qPrintable(dir.path()));
        for (const auto &s : train) {
            lengths.write(QByteArray::number(s.input.cols()) + '\n');
            data.write(reinterpret_cast<const char *>(s.input.data()), qint64(s.input.size() * 4));   // T x 17
            data.write(reinterpret_cast<const char *>(s.target.data()), qint64(s.target.size() * 4)); // T x 52
        }
        lengths.close();
        data.close();
        std::fprintf(stderr, "running PyTorch (tools/train/bench_torch_training.py)...\n");
        QProcess py;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("OPENBLAS_CORETYPE"));  // they slow OpenBLAS 2-3x on this machine
        env.remove(QStringLiteral("OPENBLAS_L2_SIZE"));
        py.setProcessEnvironment(env);
        py.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        py.start(parser.value(QStringLiteral("python")),
                 {QStringLiteral(AUBS_SOURCE_DIR "/tools/train/bench_torch_training.py"), QStringLiteral("--dir"),
                  dir.path(), QStringLiteral("--hidden"), QString::number(hidden), QStringLiteral("--batch"),
                  QString::number(batch), QStringLiteral("--threads"), QString::number(threads),
                  QStringLiteral("--padded-fraction"), parser.value(QStringLiteral("torch-fraction")),
                  QStringLiteral("--packed-fraction"), parser.value(QStringLiteral("packed-fraction"))});
        if (!py.waitForFinished(-1) || py.exitCode() != 0) {
            std::fprintf(stderr, "PyTorch side failed (use --no-torch to skip it)\n");
            return 1;
        }
        torch = QJsonDocument::fromJson(py.readAllStandardOutput()).object();
    }

    TrainingOptions o;
    o.hidden = hidden;
    o.batchSize = batch;
    o.threads = threads;
    o.epochs = 1;
    TrainingRun run(o, train, validation, initialWeights(17, hidden, 52, 0.01, 42));
    const int batches = (count + batch - 1) / batch;
    const int stopAt = std::max(1, int(fraction * batches + 0.5));
    std::atomic_bool stop{false};
    int done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    run.runEpoch(&stop, [&](int b, int total, double) {
        done = b;
        if (b % 50 == 0)
            std::fprintf(stderr, "  batch %d/%d\n", b, total);
        stop = b >= stopAt && b < total;
    });
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double epoch = elapsed * double(batches) / double(done);
    const double epochCpu = double(std::clock() - c0) / CLOCKS_PER_SEC * double(batches) / double(done);
    const double peak = measurePeakGemmFlops(threads, 3.0);

    std::printf("load average after:  %s\n\n", qPrintable(loadAverage()));
    std::printf("%-52s %12s %12s %10s %14s %10s\n", "one epoch, H = 256, batch 8", "s / epoch", "frames / s", "vs aubs",
                "CPU s / epoch", "vs aubs");
    std::printf("%-52s %12.1f %12.0f %10s %14.1f %10s\n",
                qPrintable(QStringLiteral("aubs (core/train), %1 threads%2").arg(threads).arg(done < batches ? QStringLiteral(", %1 of %2 batches").arg(done).arg(batches) : QString())),
                epoch, double(frames) / epoch, "1.0x", epochCpu, "1.0x");
    for (const char *form : {"padded", "packed"}) {
        const QJsonObject r = torch.value(QLatin1String(form)).toObject();
        if (r.isEmpty())
            continue;
        const double s = r.value(QLatin1String("epoch_seconds")).toDouble();
        const double cpu = r.value(QLatin1String("epoch_cpu_seconds")).toDouble();
        std::printf("%-52s %12.1f %12.0f %9.1fx %14.1f %9.1fx\n",
                    qPrintable(QStringLiteral("PyTorch %1 %2, %3 of %4 batches, extrapolated")
                                   .arg(QString::fromLatin1(torch.value(QLatin1String("torch")).toString().toLatin1()))
                                   .arg(QLatin1String(form))
                                   .arg(r.value(QLatin1String("batches")).toInt())
                                   .arg(batches)),
                    s, double(frames) / s, s / epoch, cpu, cpu / epochCpu);
    }
    if (!torch.isEmpty())
        std::printf("PyTorch's BLAS: %s\n", qPrintable(torch.value(QLatin1String("blas")).toString()));
    std::printf("\nmachine peak (Eigen SGEMM 1024^3 on %d threads, -march=native): %.1f GFLOP/s\n", threads, peak * 1e-9);
    std::printf("aubs: %.1f GFLOP/s = %.1f%% of that peak\n", tflop * 1e3 / epoch, 100.0 * tflop * 1e12 / epoch / peak);
    return 0;
}
