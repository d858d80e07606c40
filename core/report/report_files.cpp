#include "core/report/report_files.h"

#include "core/io/atomic_write.h"

#include <QDir>
#include <QFileInfo>

namespace aubs::report {

QStringList writeReportFiles(const QString &htmlPath, const ReportContent &content, const metrics::MetricsRun &run,
                             const ReportOptions &options, const PdfWriter &pdf)
{
    QStringList written;
    writeFileAtomically(htmlPath, toHtml(content.document).toUtf8());
    written << htmlPath;
    const QFileInfo info(htmlPath);
    const QString base = info.dir().filePath(info.completeBaseName());
    writeReportData(base + QStringLiteral("-data"), run, options, content.provenance);
    written << base + QStringLiteral("-data/");
    if (pdf) {
        pdf(content.document, base + QStringLiteral(".pdf"));
        written << base + QStringLiteral(".pdf");
    }
    return written;
}

}  // namespace aubs::report
