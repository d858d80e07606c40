// aubs compare-video: per-frame SSIM and PSNR of two videos, as the paper's video_comparison notebook.

#include "cli_support.h"

#include "core/io/atomic_write.h"
#include "core/metrics/video_comparison_io.h"

#include <QJsonDocument>
#include <cmath>

namespace aubs::cli {
namespace {

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("a"), QStringLiteral("Reference video (e.g. the avatar driven by ground truth)."));
    parser.addPositionalArgument(QStringLiteral("b"), QStringLiteral("Compared video (e.g. the avatar driven by a prediction)."));
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print the comparison as JSON on stdout.")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("Write per-frame values to FILE (.json or .csv)."), QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("diff-video"), QStringLiteral("Write the SSIM difference map with boxed regions as an MPEG-4 video."),
                      QStringLiteral("FILE.mp4")});
    parser.addOption({QStringLiteral("ssim-window"), QStringLiteral("uniform7 (the notebook's skimage default) or gaussian11 (Wang et al.)."),
                      QStringLiteral("W"), QStringLiteral("uniform7")});
    parser.addOption({QStringLiteral("max-frames"), QStringLiteral("Compare at most N frames."), QStringLiteral("N"), QStringLiteral("0")});
    parseOrExit(parser, QStringLiteral("compare-video"),
                QStringLiteral("Per-frame SSIM (grayscale) and PSNR (peak 255) of two videos up to the shorter one, the SSIM\n"
                               "difference map thresholded with Otsu and its regions over 40 px boxed, as the paper's\n"
                               "video_comparison notebook. PSNR is computed in double precision; the notebook's uint8\n"
                               "arithmetic wraps squared differences modulo 256, reported beside it as psnr_paper_uint8.\n"
                               "Example: aubs compare-video gt.mkv pred.mkv --out frames.csv --diff-video diff.mp4"),
                args);
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 2)
        throw UsageError(QStringLiteral("give two videos"));
    metrics::VideoComparisonOptions o;
    const QString window = parser.value(QStringLiteral("ssim-window"));
    if (window == QLatin1String("gaussian11"))
        o.window = metrics::SsimWindow::Gaussian11;
    else if (window != QLatin1String("uniform7"))
        throw UsageError(QStringLiteral("--ssim-window expects uniform7 or gaussian11, got '%1'").arg(window));
    o.maxFrames = int(wholeNumberOption(parser, QStringLiteral("max-frames"), 0, 100000000, 0));
    o.differenceVideoPath = parser.value(QStringLiteral("diff-video"));
    const QString out = parser.value(QStringLiteral("out"));
    refuseOutputOntoInputs(out, pos);
    refuseOutputOntoInputs(o.differenceVideoPath, pos);
    if (!out.isEmpty() && !o.differenceVideoPath.isEmpty())
        refuseOutputOntoInputs(out, {o.differenceVideoPath});
    o.progress = [](int done, int total) { reportProgress(done, total, QStringLiteral("frames")); };
    const metrics::VideoComparison c = metrics::compareVideos(pos[0], pos[1], o);
    if (!out.isEmpty()) {
        writeFileAtomically(out, out.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) ? QJsonDocument(metrics::toJson(c)).toJson()
                                                                                 : metrics::toCsv(c).toUtf8());
    }
    if (parser.isSet(QStringLiteral("json")))
        printJson(QJsonDocument(metrics::toJson(c)));
    else
        printLine(QStringLiteral("%1 frames compared (%2 and %3 in the files), mean SSIM %4, mean PSNR %5 dB over %6 differing frames "
                                 "(%7 identical)")
                      .arg(c.frames.size())
                      .arg(c.framesA)
                      .arg(c.framesB)
                      .arg(c.meanSsim, 0, 'f', 4)
                      .arg(c.meanPsnr, 0, 'f', 2)
                      .arg(int(c.frames.size()) - c.identicalFrames)
                      .arg(c.identicalFrames));
    return kExitOk;
}

CommandRegistration reg("compare-video", QT_TRANSLATE_NOOP("aubs::cli::Commands", "per-frame SSIM/PSNR and difference boxes of two videos"), &run);

}  // namespace
}  // namespace aubs::cli
