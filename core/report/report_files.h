#pragma once
// The one writer of a report's files, for `aubs report` and the studio's File > Export report
// alike: FILE.html (self-contained), FILE-data/ (every number as CSV/JSON, writeReportData) and,
// when a PDF writer is given, FILE.pdf beside it. Every file is written atomically.

#include "core/report/metrics_report.h"

#include <functional>

namespace aubs::report {

// Draws the document as PDF at a path: core/report/pdf's writeReportPdf (Qt Gui), or empty in a
// build without it.
using PdfWriter = std::function<void(const ReportDocument &, const QString &)>;

// The paths written, in order: the HTML, the data folder (with a trailing '/'), the PDF. Throws
// FileError.
QStringList writeReportFiles(const QString &htmlPath, const ReportContent &content, const metrics::MetricsRun &run,
                             const ReportOptions &options, const PdfWriter &pdf);

}  // namespace aubs::report
