#pragma once
// The PDF form of a report: the same blocks as the HTML file, laid out by QTextDocument on a
// QPdfWriter (A4), figures rendered from their SVG by Qt Svg. Qt Gui is needed, so it is a library
// of its own beside core (aubs_report_pdf, as core/render is aubs_render); `aubs report` runs it
// on the offscreen platform (no display needed). core/report/report_files.h calls it.

#include "core/report/report_document.h"

namespace aubs::report {

// Written atomically (core/io/atomic_write.h). Throws FileError when the file cannot be written.
void writeReportPdf(const ReportDocument &doc, const QString &path);

}  // namespace aubs::report
