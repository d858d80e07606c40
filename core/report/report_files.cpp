#include "core/report/report_files.h"

#include "core/io/atomic_write.h"

#include <QDir>
#include <QFileInfo>

namespace aubs::report {

QStringList writeReportFiles(const QString &htmlPath, const ReportContent &content, const metrics::MetricsRun &run,
                             const ReportOptions &options, const PdfWriter &pdf)
{
    const QFileInfo info(htmlPath);
    const QString base = info.dir().filePath(info.completeBaseName());
    // No output may replace a file the numbers came from (the studio's export as the CLI's).
    QStringList inputs;
    for (const metrics::RecordingMetrics &m : run.result.recordings)
        inputs << m.groundTruthPath << m.predictionPath;
    inputs.removeAll(QString());
    inputs.removeDuplicates();
    for (const QString &output : {htmlPath, base + QStringLiteral(".pdf")})
        refuseOutputOntoInputs(output, inputs);
    refuseOutputFolderOntoInputs(base + QStringLiteral("-data"), inputs);
    QStringList written;
    writeFileAtomically(htmlPath, toHtml(content.document).toUtf8());
    written << htmlPath;
    writeReportData(base + QStringLiteral("-data"), run, options, content.provenance);
    written << base + QStringLiteral("-data/");
    if (pdf) {
        pdf(content.document, base + QStringLiteral(".pdf"));
        written << base + QStringLiteral(".pdf");
    }
    return written;
}

}  // namespace aubs::report
