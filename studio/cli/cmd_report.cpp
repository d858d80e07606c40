// aubs report: one self-contained HTML comparison report, its PDF, and every number as CSV/JSON.

#include "cli_support.h"
#include "metrics_options.h"
#ifdef AUBS_HAVE_PDF
#include "report_pdf.h"
#endif

#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/metrics/video_comparison_io.h"
#include "core/model/name_normaliser.h"
#include "core/report/metrics_report.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

namespace aubs::cli {
namespace {

std::optional<metrics::VideoComparison> videoComparison(const QCommandLineParser &parser)
{
    if (parser.isSet(QStringLiteral("video-comparison"))) {
        const QString path = parser.value(QStringLiteral("video-comparison"));
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            throw FileError(path, QStringLiteral("cannot open: %1").arg(f.errorString()));
        return metrics::videoComparisonFromJson(QJsonDocument::fromJson(f.readAll()).object(), path);
    }
    const QStringList videos = parser.values(QStringLiteral("video"));
    if (videos.isEmpty())
        return std::nullopt;
    if (videos.size() != 2)
        throw UsageError(QStringLiteral("--video is given twice: the reference video, then the compared one"));
    metrics::VideoComparisonOptions o;
    o.progress = [](int done, int total) { reportProgress(done, total, QStringLiteral("video frames")); };
    return metrics::compareVideos(videos[0], videos[1], o);
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    addMetricsOptions(parser);
    parser.addOption({QStringLiteral("out"), QStringLiteral("The HTML report to write; the PDF and a <name>-data folder go beside it."),
                      QStringLiteral("FILE.html")});
    parser.addOption({QStringLiteral("title"), QStringLiteral("Report title."), QStringLiteral("TEXT")});
    parser.addOption({QStringLiteral("recording"), QStringLiteral("Key of the recording to plot (default: the one with the median RMSE)."),
                      QStringLiteral("KEY")});
    parser.addOption({QStringLiteral("shapes"), QStringLiteral("Blend shapes to plot, comma-separated (default: the four that move most)."),
                      QStringLiteral("LIST")});
    parser.addOption({QStringLiteral("lag"), QStringLiteral("Lag table of `aubs lag --out` to summarise."), QStringLiteral("lag.csv")});
    addRepeatableOption(parser, {QStringLiteral("video"), QStringLiteral("Compare two videos (give twice: reference, then compared)."),
                                 QStringLiteral("FILE")});
    addRepeatableOption(parser, {QStringLiteral("agreement"),
                      QStringLiteral("Include a coding agreement written by `aubs agree --json > FILE.json` (repeatable)."),
                      QStringLiteral("FILE.json")});
    parser.addOption({QStringLiteral("video-comparison"), QStringLiteral("Include a comparison written by `aubs compare-video --out FILE.json`."),
                      QStringLiteral("FILE.json")});
    parser.addOption({QStringLiteral("no-pdf"), QStringLiteral("Write only the HTML and the data.")});
    addBatchOptions(parser);
    parseOrExit(parser, QStringLiteral("report"),
                QStringLiteral("Writes a comparison report of predictions against ground truth: one self-contained HTML file\n"
                               "(summary with bootstrap intervals, per-blend-shape bars, curves and an error heatmap of one\n"
                               "recording, tables per recording and group, lag and video comparison when given, provenance\n"
                               "with SHA-256 of every input), the same as PDF, and every number as CSV/JSON in <name>-data/.\n"
                               "Example: aubs report --gt whole_test_dataset --pred GRU=GRUNetPack_RMSELoss_whole --out report.html"),
                args);
    if (!parser.isSet(QStringLiteral("out")))
        throw UsageError(QStringLiteral("--out FILE.html is required"));
    const QString out = parser.value(QStringLiteral("out"));
    const QFileInfo info(out);
    const QString base = info.dir().filePath(info.completeBaseName());
    {  // every output (HTML, PDF, data folder) apart from every input, before anything is read
        QStringList inputs = metricsInputs(parser) + parser.values(QStringLiteral("video")) + parser.values(QStringLiteral("agreement"));
        inputs << parser.value(QStringLiteral("lag")) << parser.value(QStringLiteral("video-comparison"));
        for (const QString &output : {out, base + QStringLiteral(".pdf")})
            refuseOutputOntoInputs(output, inputs);
        refuseOutputFolderOntoInputs(base + QStringLiteral("-data"), inputs);
    }
    const metrics::MetricsRequest request = metricsRequest(parser);
    report::ReportOptions options;
    if (parser.isSet(QStringLiteral("title")))
        options.title = parser.value(QStringLiteral("title"));
    options.recordingKey = parser.value(QStringLiteral("recording"));
    if (parser.isSet(QStringLiteral("shapes"))) {
        options.shapes = parser.value(QStringLiteral("shapes")).split(QLatin1Char(','), Qt::SkipEmptyParts);
        QStringList unknown;
        for (QString &s : options.shapes) {
            const auto canonical = names::blendShape(s.trimmed());
            if (!canonical)
                unknown << s;
            else
                s = *canonical;
        }
        if (!unknown.isEmpty() || options.shapes.isEmpty())
            throw UsageError(QStringLiteral("--shapes: %1 is not an ARKit blend shape (e.g. jawOpen,eyeBlinkLeft)")
                                 .arg(unknown.isEmpty() ? parser.value(QStringLiteral("shapes")) : unknown.join(QStringLiteral(", "))));
    }
    if (parser.isSet(QStringLiteral("lag"))) {
        options.lagSource = parser.value(QStringLiteral("lag"));
        options.lag = report::readLagTable(options.lagSource);
    }
    options.video = videoComparison(parser);
    for (const QString &path : parser.values(QStringLiteral("agreement"))) {
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly))
            throw FileError(path, QStringLiteral("cannot open: %1").arg(f.errorString()));
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
        if (doc.isNull())
            throw FileError(path, QStringLiteral("not JSON: %1 at byte %2").arg(error.errorString()).arg(error.offset));
        options.agreements.emplace_back(path, annotation::agreementFromJson(doc.object(), path));
    }
    options.commandLine = QCoreApplication::arguments();
    options.jobs = jobsOption(parser);

    const metrics::MetricsRun run = runMetricsFromOptions(parser, request);
    reportProblems(run.result);
    const report::ReportContent content = report::buildMetricsReport(request, run, options);
    writeFileAtomically(out, report::toHtml(content.document).toUtf8());
    report::writeReportData(base + QStringLiteral("-data"), run, options, content.provenance);
    QString written = out + QStringLiteral(", ") + base + QStringLiteral("-data/");
    if (!parser.isSet(QStringLiteral("no-pdf"))) {
#ifdef AUBS_HAVE_PDF
        writeReportPdf(content.document, base + QStringLiteral(".pdf"));
        written += QStringLiteral(", ") + base + QStringLiteral(".pdf");
#else
        printError(QStringLiteral("no PDF: this aubs was built without Qt Gui (AUBS_BUILD_GUI=OFF)"));
#endif
    }
    printError(QStringLiteral("wrote %1").arg(written));
    return run.result.failures.empty() ? kExitOk : kExitBadInput;
}

// needsGui: the PDF is drawn with Qt Gui (offscreen platform, no display needed).
CommandRegistration reg("report", QT_TRANSLATE_NOOP("aubs::cli::Commands", "comparison report (HTML + PDF) with plots, tables and provenance"), &run, true);

}  // namespace
}  // namespace aubs::cli
