#pragma once
// File > Export report: the same report as `aubs report`, by the same writer (core/report's
// writeReportFiles: HTML with inline SVG plots, the <name>-data folder of CSV/JSON, and the PDF of
// core/report/pdf), made on a worker thread with progress and cancel, for the studio's current
// recording (sessionRequest of widgets/metrics/recording_evaluation.h, the metrics panel's request)
// or for the data set the dataset panel shows.

#include "core/metrics/metrics_run.h"
#include "core/report/metrics_report.h"
#include "widgets/metrics/background_job.h"
#include "widgets/metrics/recording_evaluation.h"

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

// Progress 0-100 and the outcome as the future's one result.
using ReportExportJob = BackgroundJob<ReportExportOutcome>;
ReportExportJob startReportExport(ReportExport what, int jobs);

}  // namespace aubs::studio
