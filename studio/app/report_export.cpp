#include "report_export.h"

#include "report_pdf.h"

#include "core/io/file_error.h"
#include "core/project/project.h"
#include "widgets/session/session.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QPromise>
#include <cmath>

namespace aubs::studio {

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::studio::ReportExport)
};

// Metrics take 90% of the bar, the report itself the rest.
constexpr int kMetricsShare = 90;

void run(QPromise<ReportExportOutcome> &promise, const ReportExport &what, int jobs,
         const std::shared_ptr<std::atomic_bool> &cancel)
{
    ReportExportOutcome out;
    promise.setProgressRange(0, 100);
    try {
        metrics::RunControl control;
        control.jobs = jobs;
        control.cancel = cancel.get();
        control.progress = [&](int done, int total, const QString &) {
            if (promise.isCanceled())
                cancel->store(true);
            promise.setProgressValue(total > 0 ? done * kMetricsShare / total : 0);
        };
        const metrics::MetricsRun run = metrics::runMetrics(what.request, control);
        if (cancel->load() || promise.isCanceled()) {
            out.cancelled = true;
            promise.addResult(out);
            return;
        }
        for (const metrics::FileFailure &f : run.result.failures)
            out.problems << f.message;
        const report::ReportContent content = report::buildMetricsReport(what.request, run, what.options);
        // The same three outputs, in the same places, as `aubs report --out`.
        const QByteArray bytes = report::toHtml(content.document).toUtf8();
        QFile html(what.htmlPath);
        if (!html.open(QIODevice::WriteOnly | QIODevice::Truncate) || html.write(bytes) != bytes.size())
            throw FileError(what.htmlPath, Text::tr("cannot write: %1").arg(html.errorString()));
        html.close();
        out.written << what.htmlPath;
        const QFileInfo info(what.htmlPath);
        const QString base = info.dir().filePath(info.completeBaseName());
        report::writeReportData(base + QStringLiteral("-data"), run, what.options, content.provenance);
        out.written << base + QStringLiteral("-data/");
        promise.setProgressValue(95);
        if (what.pdf) {
            cli::writeReportPdf(content.document, base + QStringLiteral(".pdf"));
            out.written << base + QStringLiteral(".pdf");
        }
        promise.setProgressValue(100);
    } catch (const FileError &e) {
        out.error = e.toString();
    } catch (const std::exception &e) {
        out.error = QString::fromUtf8(e.what());
    }
    promise.addResult(out);
}

}  // namespace

std::optional<metrics::MetricsRequest> recordingRequest(const Session &session, metrics::CompareMode mode,
                                                        const AnnotationRestriction &restriction, QString *why)
{
    const Recording &rec = session.recording();
    const RecordingTrack *gt = rec.firstOfRole(TrackRole::GroundTruth);
    const std::vector<const RecordingTrack *> predictions = rec.ofRole(TrackRole::Prediction);
    if (!gt || predictions.empty()) {
        *why = Text::tr("The recording needs a ground-truth track and at least one prediction track.");
        return std::nullopt;
    }
    const auto fileOf = [why](const RecordingTrack &t) -> QString {
        const QString path = trackPath(t);
        if (path.isEmpty() || !QFileInfo(path).isFile())
            *why = Text::tr("The track \"%1\" has no file on disk (save it first): the report reads the files.").arg(t.name);
        return QFileInfo(path).isFile() ? path : QString();
    };
    metrics::MetricsRequest r;
    r.pairing.groundTruthPath = fileOf(*gt);
    if (r.pairing.groundTruthPath.isEmpty())
        return std::nullopt;
    QStringList names;
    for (const RecordingTrack *p : predictions) {
        metrics::PredictionSource s{p->name, fileOf(*p), {}};
        if (s.path.isEmpty())
            return std::nullopt;
        for (int i = 2; names.contains(s.name); ++i)
            s.name = QStringLiteral("%1 (%2)").arg(p->name).arg(i);
        names << s.name;
        r.pairing.predictions.push_back(s);
    }
    r.options.align.mode = mode;
    const double offset = predictions.front()->offsetSeconds - gt->offsetSeconds;
    const bool shared = std::all_of(predictions.begin(), predictions.end(), [&](const RecordingTrack *p) {
        return std::abs(p->offsetSeconds - gt->offsetSeconds - offset) < 1e-9;
    });
    if (mode == metrics::CompareMode::Time && shared)
        r.options.align.predictionOffset = offset;
    if (!restriction.tier.isEmpty()) {
        // The same windows as the metrics panel scores inside.
        const std::optional<RecordingEvaluationInput> in = evaluationInput(session, r.options, restriction, why);
        if (!in)
            return std::nullopt;
        r.options.align.intervals = groundTruthIntervals(*in);
        if (r.options.align.intervals.empty()) {
            *why = Text::tr("The annotation selection (%1) leaves no time to score.").arg(selectionName(restriction));
            return std::nullopt;
        }
    }
    return r;
}

ReportExportJob startReportExport(ReportExport what, int jobs)
{
    return ReportExportJob::start(run, std::move(what), jobs);
}

}  // namespace aubs::studio
