#pragma once
// The comparison report of a metrics run: summary with confidence intervals, per-blend-shape
// bars, ground truth against every prediction set for chosen shapes of one recording, the error
// heatmap of that recording, per-recording and per-group tables, the lag summary and the video
// comparison when given, unpaired files, and provenance. Built as a ReportDocument (HTML here,
// PDF outside core), with every number also written as CSV/JSON by writeReportData.

#include "core/align/lag_table.h"
#include "core/annotation/agreement.h"
#include "core/metrics/metrics_run.h"
#include "core/metrics/video_similarity.h"
#include "core/report/provenance.h"
#include "core/report/report_document.h"

#include <optional>

namespace aubs::report {

struct ReportOptions {
    QString title = QStringLiteral("Blend-shape predictions against ground truth");
    QString recordingKey;   // recording for curves and heatmap; empty: the one with the median RMSE
    QStringList shapes;     // curves; empty: the four shapes the ground truth moves most
    std::vector<align::LagRow> lag;  // align::readLagTable; empty: no lag section
    QString lagSource;
    std::optional<metrics::VideoComparison> video;
    // Agreement of codings with OpenFace or between coders (`aubs agree --json` outputs).
    std::vector<std::pair<QString, annotation::AgreementReport>> agreements;  // source file, report
    QStringList commandLine;
    int jobs = 1;           // for hashing inputs
};

struct ReportContent {
    ReportDocument document;
    Provenance provenance;
    QString shownRecording;  // key of the recording plotted
};

// Reads the shown recording's files again (aubs::readTrack) for its curves. Throws FileError.
ReportContent buildMetricsReport(const metrics::MetricsRequest &request, const metrics::MetricsRun &run,
                                 const ReportOptions &options);

// Writes folder/metrics.json (with per-shape scores), recordings.csv, shapes.csv (per recording
// and shape), summary.csv (means, frame-weighted means, intervals, groups), lag.csv and
// video.csv when present, and provenance.json. Throws FileError.
void writeReportData(const QString &folder, const metrics::MetricsRun &run, const ReportOptions &options,
                     const Provenance &provenance);

}  // namespace aubs::report
