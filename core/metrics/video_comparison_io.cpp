#include "core/metrics/video_comparison_io.h"

#include "core/io/csv_table.h"
#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <cmath>
#include <limits>

namespace aubs::metrics {

namespace {

QJsonValue number(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

double numberOrInf(const QJsonValue &v)
{
    return v.isDouble() ? v.toDouble() : std::numeric_limits<double>::infinity();
}

}  // namespace

QJsonObject toJson(const VideoComparison &c)
{
    QJsonObject o;
    o.insert(QStringLiteral("tool"), QStringLiteral("aubs compare-video"));
    o.insert(QStringLiteral("version"), QStringLiteral(AUBS_VERSION));
    o.insert(QStringLiteral("a"), c.pathA);
    o.insert(QStringLiteral("b"), c.pathB);
    o.insert(QStringLiteral("frames_a"), c.framesA);
    o.insert(QStringLiteral("frames_b"), c.framesB);
    o.insert(QStringLiteral("width"), c.width);
    o.insert(QStringLiteral("height"), c.height);
    o.insert(QStringLiteral("fps"), c.fps);
    o.insert(QStringLiteral("ssim_window"), ssimWindowName(c.window));
    o.insert(QStringLiteral("mean_ssim"), number(c.meanSsim));
    o.insert(QStringLiteral("mean_psnr"), number(c.meanPsnr));
    o.insert(QStringLiteral("identical_frames"), c.identicalFrames);
    o.insert(QStringLiteral("psnr_note"),
             QStringLiteral("psnr: peak 255 in double precision over the colour frames, mean over frames that differ; "
                            "psnr_paper_uint8: the video_comparison notebook's value, whose uint8 arithmetic wraps "
                            "each squared difference modulo 256"));
    QJsonArray frames;
    for (const FrameComparison &f : c.frames)
        frames.append(QJsonObject{{QStringLiteral("frame"), f.frame},
                                  {QStringLiteral("ssim"), number(f.ssim)},
                                  {QStringLiteral("psnr"), number(f.psnr)},
                                  {QStringLiteral("psnr_paper_uint8"), number(f.psnrPaperUint8)},
                                  {QStringLiteral("regions"), f.regions},
                                  {QStringLiteral("differing_area"), f.differingArea}});
    o.insert(QStringLiteral("frames"), frames);
    return o;
}

VideoComparison videoComparisonFromJson(const QJsonObject &o, const QString &path)
{
    if (o.value(QStringLiteral("tool")).toString() != QLatin1String("aubs compare-video") || !o.value(QStringLiteral("frames")).isArray())
        throw FileError(path, QCoreApplication::translate("aubs::metrics",
                                  "not an `aubs compare-video --out FILE.json` output (expected \"tool\": \"aubs compare-video\" and \"frames\")"));
    VideoComparison c;
    c.pathA = o.value(QStringLiteral("a")).toString();
    c.pathB = o.value(QStringLiteral("b")).toString();
    c.framesA = o.value(QStringLiteral("frames_a")).toInt();
    c.framesB = o.value(QStringLiteral("frames_b")).toInt();
    c.width = o.value(QStringLiteral("width")).toInt();
    c.height = o.value(QStringLiteral("height")).toInt();
    c.fps = o.value(QStringLiteral("fps")).toDouble();
    c.window = o.value(QStringLiteral("ssim_window")).toString() == QLatin1String("gaussian11") ? SsimWindow::Gaussian11
                                                                                                : SsimWindow::PaperUniform7;
    c.meanSsim = o.value(QStringLiteral("mean_ssim")).toDouble(std::nan(""));
    c.meanPsnr = numberOrInf(o.value(QStringLiteral("mean_psnr")));
    c.identicalFrames = o.value(QStringLiteral("identical_frames")).toInt();
    for (const QJsonValue &v : o.value(QStringLiteral("frames")).toArray()) {
        const QJsonObject f = v.toObject();
        c.frames.push_back({f.value(QStringLiteral("frame")).toInt(), f.value(QStringLiteral("ssim")).toDouble(std::nan("")),
                            numberOrInf(f.value(QStringLiteral("psnr"))), numberOrInf(f.value(QStringLiteral("psnr_paper_uint8"))),
                            f.value(QStringLiteral("regions")).toInt(), f.value(QStringLiteral("differing_area")).toDouble()});
    }
    return c;
}

QString toCsv(const VideoComparison &c)
{
    QString out = csvRecord({QStringLiteral("frame"), QStringLiteral("ssim"), QStringLiteral("psnr"), QStringLiteral("psnr_paper_uint8"),
                             QStringLiteral("regions"), QStringLiteral("differing_area")});
    for (const FrameComparison &f : c.frames)
        out += csvRecord({QString::number(f.frame), csvNumber(f.ssim), csvNumber(f.psnr), csvNumber(f.psnrPaperUint8),
                          QString::number(f.regions), csvNumber(f.differingArea)});
    return out;
}

}  // namespace aubs::metrics
