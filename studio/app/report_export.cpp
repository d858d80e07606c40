#include "report_export.h"

#include "core/io/file_error.h"
#include "core/report/pdf/report_pdf.h"
#include "core/report/report_files.h"

#include <QPromise>

namespace aubs::studio {

namespace {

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
        // The same three outputs, in the same places, by the same writer as `aubs report --out`.
        out.written = report::writeReportFiles(what.htmlPath, content, run, what.options,
                                               what.pdf ? report::PdfWriter(report::writeReportPdf) : report::PdfWriter());
        promise.setProgressValue(100);
    } catch (const FileError &e) {
        out.error = e.toString();
    } catch (const std::exception &e) {
        out.error = QString::fromUtf8(e.what());
    }
    promise.addResult(out);
}

}  // namespace

ReportExportJob startReportExport(ReportExport what, int jobs)
{
    return ReportExportJob::start(run, std::move(what), jobs);
}

}  // namespace aubs::studio
