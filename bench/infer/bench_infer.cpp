// bench_infer: the paper's test-set shape (750 recordings, ~360,000 frames, GRUNetPack H = 256)
// through the C++ inference and, side by side in the same run, through PyTorch
// (tools/infer/bench_torch.py, same weights, same sequences, same thread count), plus one
// streaming step. Prints a table. Targets: >= 3x PyTorch's best batch size; a step <= 20 us.
//
//   bench_infer [--threads 2] [--hidden 256] [--python /usr/bin/python3] [--no-torch]

#include "core/infer/gru_network.h"
#include "core/infer/model.h"
#include "core/infer/prediction.h"
#include "core/model/vocabulary.h"
#include "bench/peer_process.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

using namespace aubs;
using namespace aubs::infer;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

// The test set's shape: 750 lengths between 300 and 660 frames (mean ~480: ~360,000 frames).
std::vector<FrameMatrix> testSetShape(std::mt19937 &rng)
{
    std::uniform_int_distribution<int> length(300, 660);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    std::vector<FrameMatrix> seqs;
    for (int i = 0; i < 750; ++i) {
        FrameMatrix m(17, length(rng));
        for (Eigen::Index k = 0; k < m.size(); ++k)
            m.data()[k] = value(rng);
        seqs.push_back(std::move(m));
    }
    return seqs;
}

template <typename F>
double bestOf(int runs, F f)
{
    double best = 1e300;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, seconds(t0, Clock::now()));
    }
    return best;
}

}  // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.addHelpOption();
    parser.addOption({QStringLiteral("threads"), QStringLiteral("Threads for both sides."), QStringLiteral("N"), QStringLiteral("2")});
    parser.addOption({QStringLiteral("hidden"), QStringLiteral("GRU hidden size."), QStringLiteral("H"), QStringLiteral("256")});
    parser.addOption({QStringLiteral("python"), QStringLiteral("Python with torch."), QStringLiteral("PATH"), QStringLiteral("/usr/bin/python3")});
    parser.addOption({QStringLiteral("no-torch"), QStringLiteral("Skip the PyTorch side (random weights in C++).")});
    parser.process(app);
    const int threads = parser.value(QStringLiteral("threads")).toInt();
    const int hidden = parser.value(QStringLiteral("hidden")).toInt();

    std::mt19937 rng(42);
    const std::vector<FrameMatrix> seqs = testSetShape(rng);
    std::vector<const FrameMatrix *> ptrs;
    qint64 frames = 0;
    for (const FrameMatrix &s : seqs) {
        ptrs.push_back(&s);
        frames += s.cols();
    }

    QTemporaryDir dir;
    QJsonObject torch;
    std::shared_ptr<const Network> net;
    if (!parser.isSet(QStringLiteral("no-torch"))) {
        QFile lengths(dir.filePath(QStringLiteral("lengths.txt"))), inputs(dir.filePath(QStringLiteral("inputs.f32")));
        if (!lengths.open(QIODevice::WriteOnly) || !inputs.open(QIODevice::WriteOnly))
            return 1;
        for (const FrameMatrix &s : seqs) {
            lengths.write(QByteArray::number(s.cols()) + '\n');
            inputs.write(reinterpret_cast<const char *>(s.data()), qint64(s.size() * sizeof(float)));  // T x 17 row-major
        }
        lengths.close();
        inputs.close();
        std::fprintf(stderr, "running PyTorch (tools/infer/bench_torch.py)...\n");
        QProcess py;
        py.setProcessEnvironment(bench::peerEnvironment());
        py.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        py.start(parser.value(QStringLiteral("python")),
                 {QStringLiteral(AUBS_SOURCE_DIR "/tools/infer/bench_torch.py"), QStringLiteral("--dir"), dir.path(),
                  QStringLiteral("--hidden"), QString::number(hidden), QStringLiteral("--threads"), QString::number(threads)});
        if (!py.waitForFinished(-1) || py.exitCode() != 0) {
            std::fprintf(stderr, "PyTorch side failed (use --no-torch to skip it)\n");
            return 1;
        }
        torch = QJsonDocument::fromJson(py.readAllStandardOutput()).object();
        net = modelFromCheckpoint(dir.filePath(QStringLiteral("model.pth"))).network;
    } else {
        const float s = 1.0f / std::sqrt(float(hidden));
        net = std::make_shared<GruNetwork>(
            QStringLiteral("GRUNetPack"),
            GruWeights{Eigen::MatrixXf::Random(3 * hidden, 17) * s, Eigen::MatrixXf::Random(3 * hidden, hidden) * s,
                       Eigen::MatrixXf::Random(52, hidden) * s, Eigen::VectorXf::Random(3 * hidden) * s,
                       Eigen::VectorXf::Random(3 * hidden) * s, Eigen::VectorXf::Random(52) * s},
            true);
    }

    std::vector<FrameMatrix> outputs;
    net->predict(ptrs, threads);  // warm-up: page in, spin up threads
    const double cpp = bestOf(3, [&] { outputs = net->predict(ptrs, threads); });

    // The CLI's whole path from AU tracks: selection, / 5, moving average, network, tracks.
    std::vector<Track> tracks;
    for (const FrameMatrix &s : seqs)
        tracks.emplace_back(vocab::openFaceIntensityAus(), ChannelMatrix(s.transpose() * 5.0f),
                            regularTimestamps(int(s.cols()), 58.0), 58.0, TrackKind::ActionUnits);
    std::vector<const Track *> trackPtrs;
    for (const Track &t : tracks)
        trackPtrs.push_back(&t);
    Model model{ModelInfo{}, net};
    model.info.inputChannels = vocab::openFaceIntensityAus();
    model.info.outputChannels = vocab::arkitLiveLinkOrder();
    model.info.name = QStringLiteral("bench");
    const double full = bestOf(2, [&] { predictTracks(model, trackPtrs, {false, threads}); });

    auto stream = net->stream();
    Eigen::VectorXf y(52);
    for (int i = 0; i < 1000; ++i)
        stream->step(seqs[0].col(i % seqs[0].cols()).data(), y.data());
    std::vector<double> steps;
    for (int i = 0; i < 20000; ++i) {
        const auto t0 = Clock::now();
        stream->step(seqs[0].col(i % seqs[0].cols()).data(), y.data());
        steps.push_back(seconds(t0, Clock::now()) * 1e6);
    }
    std::sort(steps.begin(), steps.end());
    double mean = 0;
    for (double s : steps)
        mean += s / double(steps.size());

    std::printf("\nGRUNetPack H=%d, %zu recordings, %lld frames, %d threads\n\n", hidden, seqs.size(),
                static_cast<long long>(frames), threads);
    std::printf("| implementation | batch | seconds | frames/s |\n|---|---|---|---|\n");
    double torchBest = 0;
    QString torchBestBatch;
    const QJsonObject batches = torch.value(QLatin1String("batches")).toObject();
    for (auto it = batches.begin(); it != batches.end(); ++it) {
        const double s = it.value().toDouble();
        std::printf("| PyTorch %s | %s | %.3f | %.0f |\n", qPrintable(torch.value(QLatin1String("torch")).toString()),
                    qPrintable(it.key()), s, double(frames) / s);
        if (torchBest == 0 || s < torchBest) {
            torchBest = s;
            torchBestBatch = it.key();
        }
    }
    std::printf("| aubs C++ (network) | all | %.3f | %.0f |\n", cpp, double(frames) / cpp);
    std::printf("| aubs C++ (tracks: /5, moving average, network) | all | %.3f | %.0f |\n", full, double(frames) / full);
    if (torchBest > 0)
        std::printf("\nspeed-up over PyTorch's best batch size (%s): %.2fx (target >= 3x)\n", qPrintable(torchBestBatch),
                    torchBest / cpp);
    if (!torch.isEmpty())
        bench::printPeerBlas("PyTorch", torch);
    std::printf("streaming step: aubs mean %.2f us, median %.2f us, p99 %.2f us (target <= 20 us)", mean,
                steps[steps.size() / 2], steps[steps.size() * 99 / 100]);
    if (torch.contains(QLatin1String("stream_step_us")))
        std::printf("; PyTorch %.1f us", torch.value(QLatin1String("stream_step_us")).toDouble());
    std::printf("\n");
    if (!torch.isEmpty()) {
        QFile f(dir.filePath(QStringLiteral("torch_output_0.f32")));
        if (f.open(QIODevice::ReadOnly)) {
            const QByteArray b = f.readAll();
            const Eigen::Map<const FrameMatrix> expected(reinterpret_cast<const float *>(b.constData()), 52,
                                                         b.size() / qsizetype(52 * sizeof(float)));
            std::printf("parity on recording 0 (%lld frames): max |C++ - PyTorch| = %.2e\n",
                        static_cast<long long>(expected.cols()), double((outputs[0] - expected).cwiseAbs().maxCoeff()));
        }
    }
    return 0;
}
