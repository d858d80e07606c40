#pragma once
// File > Export report: the same report as `aubs report` (core/report: HTML with inline SVG plots,
// the <name>-data folder of CSV/JSON, and the PDF drawn by studio/cli/report_pdf), made on a
// worker thread with progress and cancel, for the studio's current recording or for the data set
// the dataset panel shows.

#include "core/metrics/metrics_run.h"
#include "core/report/metrics_report.h"
#include "widgets/metrics/background_job.h"
#include "widgets/metrics/recording_evaluation.h"

namespace aubs {
class Session;
}

namespace aubs::studio {

struct ReportExport {
    metrics::MetricsRequest request;
    report::ReportOptions options;
    QString htmlPath;
    bool pdf = true;
};

struct ReportExportOutcome {
    QStringList written;  // the HTML, the data folder, the PDF
    QString error;        // the FileError that stopped it, if any
    QStringList problems; // files that could not be read (the report lists them too)
    bool cancelled = false;
};

// The current recording as a report request: its ground-truth file against each prediction
// track's file, as saved on disk. In time mode the predictions' offset relative to the ground
// truth is applied when they all share it. A restriction (the metrics panel's) keeps only the
// frames inside, or outside, those annotations of the session. Returns nullopt with *why when
// there is nothing to compare, a track has no file, or the restriction leaves no time.
std::optional<metrics::MetricsRequest> recordingRequest(const Session &session, metrics::CompareMode mode,
                                                        const AnnotationRestriction &restriction, QString *why);

// Progress 0-100 and the outcome as the future's one result.
using ReportExportJob = BackgroundJob<ReportExportOutcome>;
ReportExportJob startReportExport(ReportExport what, int jobs);

}  // namespace aubs::studio
