#include "core/report/metrics_report.h"

#include "core/io/atomic_write.h"
#include "core/io/csv_table.h"
#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/metrics/video_comparison_io.h"
#include "core/model/vocabulary.h"
#include "core/report/svg_plot.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgcodecs.hpp>

namespace aubs::report {

using namespace aubs::metrics;

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::report)
};

QString fmt(double v, int decimals = 4)
{
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

QString interval(double lo, double hi)
{
    if (!std::isfinite(lo) || !std::isfinite(hi))
        return fmt(NAN);
    return QStringLiteral("%1–%2").arg(fmt(lo), fmt(hi));
}

std::vector<const RecordingMetrics *> rowsOf(const MetricsRun &run, const QString &set)
{
    std::vector<const RecordingMetrics *> rows;
    for (const RecordingMetrics &m : run.result.recordings)
        if (m.predictionSet == set)
            rows.push_back(&m);
    return rows;
}

// The recording whose first-set RMSE is the median: a typical take rather than the best or worst.
QString typicalRecording(const MetricsRun &run)
{
    if (run.summaries.empty())
        return {};
    std::vector<const RecordingMetrics *> rows = rowsOf(run, run.summaries.front().predictionSet);
    if (rows.empty())
        return {};
    std::sort(rows.begin(), rows.end(), [](auto *a, auto *b) { return a->overall.rmse < b->overall.rmse; });
    return rows[rows.size() / 2]->key.text;
}

void summarySection(ReportDocument &doc, const MetricsRun &run, const MetricsRequest &request)
{
    doc.heading(Text::tr("Summary"));
    ReportTable t;
    // One number per cell, the interval on a row of its own: with "value [low, high]" in every
    // cell the table was twice as wide as the page.
    t.header = {Text::tr("Prediction set"), Text::tr("Average"), Text::tr("Recordings"), Text::tr("Frames")};
    for (Metric m : kRecordingMetrics)
        t.header << metricLabel(m);
    t.numeric = {false, false, true, true, true, true, true, true, true, true};
    const QString level = QString::number(request.bootstrap.level * 100);
    for (const SetSummary &s : run.summaries) {
        QStringList row = {s.predictionSet, Text::tr("paper mean"), QString::number(s.all.recordings), QString::number(s.all.frames)};
        QStringList ci = {QString(), Text::tr("%1% interval").arg(level), QString(), QString()};
        QStringList fw = {QString(), Text::tr("frame-weighted"), QString(), QString()};
        for (Metric m : kRecordingMetrics) {
            row << fmt(metricValue(s.all.mean, m));
            ci << interval(metricValue(s.all.ciLow, m), metricValue(s.all.ciHigh, m));
            fw << fmt(metricValue(s.all.frameWeighted, m));
        }
        t.rows.push_back(row);
        t.rows.push_back(ci);
        t.rows.push_back(fw);
    }
    t.caption = Text::tr("Paper mean: the mean over recordings, each counting once, as the paper reports it; interval: %1% "
                   "bootstrap interval of that mean over recordings (%2 resamples, seed %3). Frame-weighted: each recording weighs by its frames.")
                    .arg(request.bootstrap.level * 100)
                    .arg(request.bootstrap.resamples)
                    .arg(request.bootstrap.seed);
    doc.table(t);
    doc.paragraph(Text::tr("Per recording, over the flattened frames × 52 values: RMSE = sqrt(mean((p − t)²) + 1e-7) (the paper's RMSELoss), "
                     "MAE = mean |p − t|, R² = 1 − Σ(t − p)² / Σ(t − mean t)² (torchmetrics R2Score on the flat vector, one pooled value), "
                     "cosine similarity of the flat vectors; activation precision = #(p and t active) / #(p active), recall = "
                     "#(p and t active) / #(t active), %1. Frames compared in %2 mode: %3.")
                      .arg(request.options.activation.threshold > 0
                               ? Text::tr("active meaning above %1").arg(request.options.activation.threshold)
                               : Text::tr("active meaning not exactly zero, as the paper"))
                      .arg(modeName(request.options.align.mode))
                      .arg(request.options.align.mode == CompareMode::Paper
                               ? Text::tr("by index, truncated to the shorter stream, as the paper")
                               : Text::tr("predictions interpolated linearly at ground-truth timestamps")));
}

void shapeSection(ReportDocument &doc, const MetricsRun &run)
{
    doc.heading(Text::tr("Per blend shape"));
    const QStringList order = vocab::arkitLiveLinkOrder();
    std::vector<std::vector<ChannelScores>> perSet;
    for (const SetSummary &s : run.summaries)
        perSet.push_back(meanChannelScores(rowsOf(run, s.predictionSet)));
    auto values = [&](size_t set, auto get) {
        std::vector<double> v(size_t(order.size()), std::nan(""));
        for (const ChannelScores &c : perSet[set]) {
            const int i = int(order.indexOf(c.name));
            if (i >= 0)
                v[size_t(i)] = get(c.scores);
        }
        return v;
    };
    auto chart = [&](const QString &title, const QString &label, auto get, std::optional<double> lo, std::optional<double> hi) {
        BarChart c;
        c.title = title;
        c.valueLabel = label;
        c.categories = order;
        c.minValue = lo;
        c.maxValue = hi;
        for (size_t s = 0; s < perSet.size(); ++s)
            c.series.push_back({run.summaries[s].predictionSet, seriesColour(int(s)), values(s, get)});
        return barChartSvg(c);
    };
    doc.figureRow(
        {{chart(Text::tr("RMSE per blend shape"), Text::tr("RMSE (lower is better)"), [](const Scores &s) { return s.rmse; }, std::nullopt, std::nullopt),
                    Text::tr("Mean over recordings of each shape's RMSE (its frames only).")},
                   {chart(Text::tr("R² per blend shape"), Text::tr("R² (higher is better; clipped at −1)"), [](const Scores &s) { return s.r2; }, -1.0, 1.0),
                    Text::tr("Shapes the ground truth never moves have no R² (no bar).")},
                   {chart(Text::tr("Activation recall per blend shape"), Text::tr("recall"), [](const Scores &s) { return s.recall; }, 0.0, 1.0),
                    Text::tr("Share of the ground truth's active frames the prediction also activates.")}},
        3);
    ReportTable t;
    t.header = {Text::tr("Blend shape"), Text::tr("Region")};
    if (perSet.size() > 1)
        t.header.prepend(Text::tr("Prediction set"));
    t.header << Text::tr("RMSE") << Text::tr("MAE") << Text::tr("R²") << Text::tr("Pearson r") << Text::tr("Precision") << Text::tr("Recall");
    t.numeric.assign(size_t(t.header.size()), true);
    t.numeric[0] = t.numeric[1] = false;
    if (perSet.size() > 1)
        t.numeric[2] = false;
    for (size_t s = 0; s < perSet.size(); ++s)
        for (const ChannelScores &c : perSet[s]) {
            QStringList row = {c.name, vocab::regionName(vocab::regionOf(c.name))};
            if (perSet.size() > 1)
                row.prepend(run.summaries[s].predictionSet);
            row << fmt(c.scores.rmse) << fmt(c.scores.mae) << fmt(c.scores.r2, 3) << fmt(c.scores.pearson, 3)
                << fmt(c.scores.precision, 3) << fmt(c.scores.recall, 3);
            t.rows.push_back(row);
        }
    t.caption = Text::tr("Means over recordings of the per-shape scores; – where undefined (a shape that never moves or never activates).");
    t.collapsed = true;
    doc.table(t);
}

// Ground-truth variance per channel, to pick the shapes worth plotting.
QStringList mostMovingShapes(const AlignedPair &a, int n)
{
    std::vector<std::pair<double, QString>> v;
    for (int c = 0; c < a.groundTruth.cols(); ++c) {
        const auto col = a.groundTruth.col(c);
        const double mean = col.mean();
        v.emplace_back((col.array() - mean).square().mean(), a.channels[c]);
    }
    std::sort(v.begin(), v.end(), [](auto &x, auto &y) { return x.first > y.first; });
    QStringList out;
    for (int i = 0; i < std::min<int>(n, int(v.size())); ++i)
        out << v[size_t(i)].second;
    return out;
}

// |prediction − ground truth|, channels by time bins, the largest in each bin: made bin by bin,
// because the whole channels x frames matrix of a long recording is larger than the report.
Eigen::MatrixXd absErrorBins(const AlignedPair &a, int bins)
{
    const Eigen::Index frames = a.groundTruth.rows();
    if (frames <= bins)
        return (a.prediction - a.groundTruth).cwiseAbs().transpose();
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(a.groundTruth.cols(), bins);
    for (Eigen::Index ch = 0; ch < a.groundTruth.cols(); ++ch)
        for (Eigen::Index f = 0; f < frames; ++f) {
            double &cell = out(ch, columnBin(f, frames, bins));
            cell = std::max(cell, std::abs(a.prediction(f, ch) - a.groundTruth(f, ch)));
        }
    return out;
}

void recordingSection(ReportDocument &doc, const MetricsRequest &request, const MetricsRun &run, const ReportOptions &o,
                      QString &shown)
{
    shown = o.recordingKey.isEmpty() ? typicalRecording(run) : o.recordingKey;
    std::vector<const RecordingMetrics *> rows;
    for (const RecordingMetrics &m : run.result.recordings)
        if (m.key.text == shown)
            rows.push_back(&m);
    if (rows.empty()) {
        if (!o.recordingKey.isEmpty())
            throw FileError(o.recordingKey, Text::tr("no compared recording has this key"));
        return;
    }
    doc.heading(Text::tr("Recording %1").arg(shown));
    // The recording as the run compared it: given in memory (the studio's tracks and offsets),
    // else read again from its files.
    PairedRecording recording;
    recording.key = rows.front()->key;
    recording.groundTruth = rows.front()->groundTruthPath;
    QStringList sets;
    for (const RecordingMetrics *m : rows) {
        recording.predictions << m->predictionPath;
        sets << m->predictionSet;
    }
    if (request.paired)
        for (const PairedRecording &given : request.paired->recordings)
            if (given.key.text == shown) {
                recording = given;
                sets = request.paired->predictionSets;
            }
    const std::shared_ptr<const Track> gt = groundTruthOf(recording);
    std::vector<AlignedPair> aligned;
    for (const RecordingMetrics *m : rows) {
        const int set = int(sets.indexOf(m->predictionSet));
        aligned.push_back(metrics::align(*gt, *predictionOf(recording, set), optionsFor(recording, set, request.options).align));
    }
    QStringList lines;
    for (const RecordingMetrics *m : rows)
        lines << Text::tr("%1: RMSE %2, R² %3, precision %4, recall %5 over %6 frames")
                     .arg(m->predictionSet, fmt(m->overall.rmse), fmt(m->overall.r2, 3), fmt(m->overall.precision, 3),
                          fmt(m->overall.recall, 3))
                     .arg(m->frames);
    doc.paragraph(Text::tr("%1. %2.")
                      .arg(o.recordingKey.isEmpty() ? Text::tr("The recording with the median RMSE of %1 (a typical take)").arg(rows.front()->predictionSet)
                                                    : Text::tr("The recording asked for"),
                           lines.join(QStringLiteral("; "))));
    const QStringList shapes = o.shapes.isEmpty() ? mostMovingShapes(aligned.front(), 4) : o.shapes;
    std::vector<ReportFigure> curves;
    for (const QString &shape : shapes) {
        LineChart c;
        c.title = shape;
        c.xLabel = Text::tr("time (s, ground-truth clock)");
        c.yLabel = Text::tr("weight");
        c.width = 560;
        c.height = 220;
        bool first = true;
        for (size_t s = 0; s < aligned.size(); ++s) {
            const int col = int(aligned[s].channels.indexOf(shape));
            if (col < 0)
                continue;
            const std::vector<double> x = aligned[s].times;
            if (first) {
                const auto g = aligned[s].groundTruth.col(col);
                c.series.push_back({Text::tr("ground truth"), kGroundTruthColour, x, std::vector<double>(g.data(), g.data() + g.size())});
                first = false;
            }
            const auto p = aligned[s].prediction.col(col);
            c.series.push_back({rows[s]->predictionSet, seriesColour(int(s)), x, std::vector<double>(p.data(), p.data() + p.size()), true});
        }
        if (!c.series.empty())
            curves.push_back({lineChartSvg(c), QString()});
    }
    doc.figureRow(curves, 2);
    doc.paragraph(Text::tr("Shapes shown: %1 (%2).").arg(shapes.join(QStringLiteral(", ")),
                                                      o.shapes.isEmpty() ? Text::tr("the four the ground truth moves most") : Text::tr("as asked")));
    const AlignedPair &a = aligned.front();
    Heatmap h;
    h.title = Text::tr("Absolute error |prediction − ground truth| of %1, every blend shape over time").arg(rows.front()->predictionSet);
    h.rows = a.channels;
    h.values = absErrorBins(a, heatmapColumns(h));
    h.xStart = a.times.empty() ? 0 : a.times.front();
    h.xEnd = a.times.empty() ? 1 : a.times.back();
    h.xLabel = Text::tr("time (s)");
    h.valueLabel = Text::tr("|error|");
    const bool binned = a.frames() > heatmapColumns(h);
    doc.figure(heatmapSvg(h), Text::tr("Rows in Live Link Face order (eyes, jaw, mouth, brows, cheeks, nose, tongue); colour scale to the "
                                 "largest error.%1")
                                  .arg(binned ? Text::tr(" Each column is the largest error of its %1 frames.").arg(a.frames() / heatmapColumns(h))
                                              : QString()));
}

void recordingsTable(ReportDocument &doc, const MetricsRun &run)
{
    doc.heading(Text::tr("Recordings"));
    ReportTable t;
    // The key already names participant, volume and script; the group tables below split by them.
    t.header = {Text::tr("Key"), Text::tr("Prediction set"), Text::tr("Frames")};
    for (Metric m : kRecordingMetrics)
        t.header << metricLabel(m);
    t.numeric = {false, false, true, true, true, true, true, true, true};
    for (const RecordingMetrics &m : run.result.recordings) {
        QStringList row = {m.key.text, m.predictionSet, QString::number(m.frames)};
        for (Metric k : kRecordingMetrics)
            row << fmt(metricValue(m.overall, k), k == Metric::Rmse || k == Metric::Mae ? 4 : 3);
        t.rows.push_back(row);
    }
    t.collapsed = t.rows.size() > 25;
    doc.table(t);

    for (const char *by : {"volume", "participant", "script"}) {
        ReportTable g;
        g.header = {Text::tr("Prediction set"), QString::fromLatin1(by), Text::tr("Recordings"), Text::tr("Frames")};
        for (Metric m : kRecordingMetrics)
            g.header << metricLabel(m);
        g.numeric = {false, false, true, true, true, true, true, true, true, true};
        for (const SetSummary &s : run.summaries)
            for (const GroupSummary &gs : s.groups)
                if (gs.by == QLatin1String(by)) {
                    QStringList row = {s.predictionSet, gs.value, QString::number(gs.summary.recordings), QString::number(gs.summary.frames)};
                    for (Metric m : kRecordingMetrics)
                        row << fmt(metricValue(gs.summary.mean, m), m == Metric::Rmse || m == Metric::Mae ? 4 : 3);
                    g.rows.push_back(row);
                }
        if (g.rows.empty())
            continue;
        doc.heading(Text::tr("By %1").arg(QString::fromLatin1(by)), 3);
        g.collapsed = g.rows.size() > 16;
        doc.table(g);
    }
}

// Per annotation label (`--by-label TIER`): each label's frames scored on their own.
void labelSection(ReportDocument &doc, const MetricsRun &run)
{
    if (run.labels.empty())
        return;
    doc.heading(Text::tr("Per annotation label"));
    QStringList labels;
    for (const LabelSummary &l : run.labels)
        if (!labels.contains(l.label))
            labels << l.label;
    BarChart c;
    c.title = Text::tr("RMSE per label");
    c.valueLabel = Text::tr("RMSE (lower is better)");
    c.categories = labels;
    c.width = 560;
    for (size_t s = 0; s < run.summaries.size(); ++s) {
        std::vector<double> v(size_t(labels.size()), std::nan(""));
        for (const LabelSummary &l : run.labels)
            if (l.predictionSet == run.summaries[s].predictionSet)
                v[size_t(labels.indexOf(l.label))] = l.mean.rmse;
        c.series.push_back({run.summaries[s].predictionSet, seriesColour(int(s)), v});
    }
    doc.figure(barChartSvg(c), Text::tr("Mean over the recordings that have the label of the RMSE over that label's frames."));
    ReportTable t;
    t.header = {Text::tr("Label"), Text::tr("Prediction set"), Text::tr("Recordings"), Text::tr("Frames")};
    for (Metric m : kRecordingMetrics)
        t.header << metricLabel(m);
    t.numeric = {false, false, true, true, true, true, true, true, true, true};
    for (const LabelSummary &l : run.labels) {
        QStringList row = {l.label, l.predictionSet, QString::number(l.recordings), QString::number(l.frames)};
        for (Metric m : kRecordingMetrics)
            row << fmt(metricValue(l.mean, m), m == Metric::Rmse || m == Metric::Mae ? 4 : 3);
        t.rows.push_back(row);
    }
    t.caption = Text::tr("Each label's frames scored on their own (pooled over its intervals within a recording), then "
                   "averaged over recordings as the paper does.");
    doc.table(t);
}

void lagSection(ReportDocument &doc, const ReportOptions &o)
{
    if (o.lag.empty())
        return;
    doc.heading(Text::tr("Lag between OpenFace and ARKit"));
    std::vector<double> lags, delays, corrs;
    for (const align::LagRow &r : o.lag) {
        lags.push_back(r.estimate.maxLag);
        delays.push_back(r.estimate.delaySeconds);
        corrs.push_back(r.estimate.maxCorr);
    }
    auto stats = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        double sum = 0;
        for (double x : v)
            sum += x;
        return std::array<double, 4>{sum / double(v.size()), v[v.size() / 2], v.front(), v.back()};
    };
    ReportTable t;
    t.header = {Text::tr("Quantity"), Text::tr("Mean"), Text::tr("Median"), Text::tr("Min"), Text::tr("Max")};
    t.numeric = {false, true, true, true, true};
    const auto l = stats(lags), d = stats(delays), c = stats(corrs);
    t.rows.push_back({Text::tr("max_lag (frames)"), fmt(l[0], 1), fmt(l[1], 0), fmt(l[2], 0), fmt(l[3], 0)});
    t.rows.push_back({Text::tr("delay (s; the paper's delay_ms column)"), fmt(d[0], 3), fmt(d[1], 3), fmt(d[2], 3), fmt(d[3], 3)});
    t.rows.push_back({Text::tr("max_corr"), fmt(c[0], 3), fmt(c[1], 3), fmt(c[2], 3), fmt(c[3], 3)});
    t.caption = Text::tr("%1 recordings from %2: lag of AU26_r against JawOpen by cross-correlation (au_bs_lagMeasure). "
                   "Negative max_lag: the ARKit stream starts later.")
                    .arg(o.lag.size())
                    .arg(o.lagSource);
    doc.table(t);
    std::map<int, int> histogram;
    for (double x : lags)
        ++histogram[int(x)];
    BarChart h;
    h.title = Text::tr("Recordings per lag");
    h.valueLabel = Text::tr("recordings");
    h.width = 520;
    BarSeries s{Text::tr("recordings"), seriesColour(0), {}};
    for (const auto &[lag, count] : histogram) {
        h.categories << Text::tr("%1 frames").arg(lag);
        s.values.push_back(count);
    }
    h.series.push_back(s);
    doc.figure(barChartSvg(h), QString());
}

void agreementSection(ReportDocument &doc, const ReportOptions &o)
{
    if (o.agreements.empty())
        return;
    doc.heading(Text::tr("Coding agreement"));
    for (const auto &[source, r] : o.agreements) {
        ReportTable t;
        t.header = {Text::tr("AU / label"), Text::tr("kappa"), Text::tr("precision"), Text::tr("recall"), Text::tr("F1"), Text::tr("events (reference / other)"),
                    Text::tr("matched"), Text::tr("mean |onset| s"), Text::tr("mean |offset| s")};
        t.numeric = {false, true, true, true, true, true, true, true, true};
        for (const annotation::LabelAgreement &l : r.labels)
            t.rows.push_back({l.label, fmt(l.frames.kappa(), 3), fmt(l.frames.precision(), 3), fmt(l.frames.recall(), 3),
                              fmt(l.frames.f1(), 3), QStringLiteral("%1 / %2").arg(l.events.referenceEvents).arg(l.events.otherEvents),
                              QString::number(l.events.matched), fmt(l.events.meanAbsOnsetError, 3), fmt(l.events.meanAbsOffsetError, 3)});
        t.caption = Text::tr("%1 against %2 over %3 frames%4 (%5). Cohen's kappa frame by frame; precision and recall take the "
                       "first as the reference; events matched one to one by overlap.")
                        .arg(r.reference, r.other)
                        .arg(r.frames)
                        .arg(r.excludedFrames ? Text::tr(", %1 OpenFace frames without tracking left out").arg(r.excludedFrames) : QString())
                        .arg(source);
        doc.table(t);
    }
}

void videoSection(ReportDocument &doc, const ReportOptions &o)
{
    if (!o.video)
        return;
    const VideoComparison &v = *o.video;
    doc.heading(Text::tr("Video comparison"));
    doc.paragraph(Text::tr("%1 against %2: %3 frames compared (%4 and %5 in the files), %6x%7. Mean SSIM %8 (grayscale, %9 window); "
                     "mean PSNR %10 dB over %11 differing frames, %12 frames identical. PSNR uses peak 255 in double precision "
                     "over the colour frames; the paper's notebook subtracted uint8 arrays, which wraps squared differences "
                     "modulo 256 (its value is kept per frame in video.csv as psnr_paper_uint8).")
                      .arg(QFileInfo(v.pathA).fileName(), QFileInfo(v.pathB).fileName())
                      .arg(v.frames.size())
                      .arg(v.framesA)
                      .arg(v.framesB)
                      .arg(v.width)
                      .arg(v.height)
                      .arg(fmt(v.meanSsim), v.window == SsimWindow::PaperUniform7 ? Text::tr("the notebook's 7×7 uniform") : Text::tr("11×11 Gaussian"),
                           fmt(v.meanPsnr, 2))
                      .arg(int(v.frames.size()) - v.identicalFrames)
                      .arg(v.identicalFrames));
    LineChart s, p;
    s.title = Text::tr("SSIM per frame");
    p.title = Text::tr("PSNR per frame (identical frames omitted)");
    s.xLabel = p.xLabel = Text::tr("frame");
    s.yLabel = QStringLiteral("SSIM");
    p.yLabel = QStringLiteral("dB");
    s.width = p.width = 560;
    LineSeries ss{QStringLiteral("SSIM"), seriesColour(0), {}, {}}, ps{QStringLiteral("PSNR"), seriesColour(1), {}, {}};
    for (const FrameComparison &f : v.frames) {
        ss.x.push_back(f.frame);
        ss.y.push_back(f.ssim);
        ps.x.push_back(f.frame);
        ps.y.push_back(std::isfinite(f.psnr) ? f.psnr : std::nan(""));
    }
    s.series.push_back(ss);
    p.series.push_back(ps);
    doc.figureRow({{lineChartSvg(s), QString()}, {lineChartSvg(p), QString()}});
    if (!v.worstFramePanel.empty()) {
        std::vector<uchar> png;
        cv::imencode(".png", v.worstFramePanel, png);
        doc.figure(imageSvg(png, v.worstFramePanel.cols, v.worstFramePanel.rows,
                            Text::tr("Frame %1, the lowest SSIM (%2)").arg(v.worstFrame).arg(fmt(v.frames[size_t(v.worstFrame)].ssim))),
                   Text::tr("Left: %1; middle: %2; right: the SSIM map (dark = different) with regions over 40 px boxed, as the notebook draws them.")
                       .arg(QFileInfo(v.pathA).fileName(), QFileInfo(v.pathB).fileName()));
    }
}

void problemsSection(ReportDocument &doc, const MetricsRun &run)
{
    const MetricsResult &r = run.result;
    ReportTable t;
    t.header = {Text::tr("Problem"), Text::tr("File")};
    for (const QString &f : r.unpairedGroundTruth)
        t.rows.push_back({Text::tr("ground truth without prediction"), f});
    for (size_t s = 0; s < r.unpairedPredictions.size(); ++s)
        for (const QString &f : r.unpairedPredictions[s])
            t.rows.push_back({Text::tr("%1 prediction without ground truth").arg(r.predictionSets.value(int(s))), f});
    for (const QString &f : r.unmatchedNames)
        t.rows.push_back({Text::tr("name does not match the key pattern"), f});
    for (const QString &f : r.duplicateKeys)
        t.rows.push_back({Text::tr("key found twice"), f});
    for (const FileFailure &f : r.failures)
        t.rows.push_back({Text::tr("could not be read or compared"), f.message});
    if (t.rows.empty())
        return;
    doc.heading(Text::tr("Files left out"));
    t.collapsed = t.rows.size() > 10;
    doc.table(t);
}

void provenanceSection(ReportDocument &doc, const Provenance &p)
{
    doc.heading(Text::tr("Provenance"));
    doc.paragraph(Text::tr("Created %1 by aubs %2. Command: %3").arg(p.createdUtc, p.toolVersion, p.commandLine.join(QLatin1Char(' '))));
    doc.paragraph(Text::tr("Settings: %1").arg(QString::fromUtf8(QJsonDocument(p.settings).toJson(QJsonDocument::Compact))));
    ReportTable t;
    t.header = {Text::tr("Role"), Text::tr("File"), Text::tr("Bytes"), QStringLiteral("SHA-256")};
    t.numeric = {false, false, true, false};
    for (const InputFile &f : p.files)
        t.rows.push_back({f.role, f.path, QString::number(f.bytes), f.sha256});
    t.collapsed = t.rows.size() > 12;
    t.caption = Text::tr("%1 input files.").arg(p.files.size());
    doc.table(t);
}

}  // namespace

ReportContent buildMetricsReport(const MetricsRequest &request, const MetricsRun &run, const ReportOptions &o)
{
    ReportContent out;
    ReportDocument &doc = out.document;
    doc.title = o.title;
    doc.subtitle = Text::tr("%1 recordings, prediction sets %2, %3 mode · aubs %4 · %5")
                       .arg(run.summaries.empty() ? 0 : run.summaries.front().all.recordings)
                       .arg(run.result.predictionSets.join(QStringLiteral(", ")), modeName(request.options.align.mode),
                            QStringLiteral(AUBS_VERSION), QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyy-MM-dd HH:mm 'UTC'")));

    std::vector<std::pair<QString, QString>> files;
    QStringList seen;
    for (const RecordingMetrics &m : run.result.recordings) {
        // A track held only in memory (never saved) has no file to hash.
        if (!seen.contains(m.groundTruthPath) && !m.groundTruthPath.isEmpty()) {
            seen << m.groundTruthPath;
            files.emplace_back(Text::tr("ground truth"), m.groundTruthPath);
        }
        if (!m.predictionPath.isEmpty())
            files.emplace_back(m.predictionSet, m.predictionPath);
    }
    if (!o.lagSource.isEmpty())
        files.emplace_back(Text::tr("lag table"), o.lagSource);
    for (const auto &a : o.agreements)
        files.emplace_back(Text::tr("agreement"), a.first);
    if (o.video) {
        files.emplace_back(Text::tr("video"), o.video->pathA);
        files.emplace_back(Text::tr("video"), o.video->pathB);
    }
    out.provenance.files = hashFiles(files, o.jobs);
    out.provenance.settings = run.result.settings;
    out.provenance.createdUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    out.provenance.commandLine = o.commandLine;

    if (run.result.recordings.empty())
        doc.paragraph(Text::tr("No recording could be compared: see the files left out below."));
    else {
        summarySection(doc, run, request);
        recordingSection(doc, request, run, o, out.shownRecording);
        shapeSection(doc, run);
        labelSection(doc, run);
        recordingsTable(doc, run);
    }
    lagSection(doc, o);
    agreementSection(doc, o);
    videoSection(doc, o);
    problemsSection(doc, run);
    provenanceSection(doc, out.provenance);
    return out;
}

void writeReportData(const QString &folder, const MetricsRun &run, const ReportOptions &o, const Provenance &provenance)
{
    if (!QDir().mkpath(folder))
        throw FileError(folder, Text::tr("cannot create the folder"));
    const QDir dir(folder);
    writeResultFile(dir.filePath(QStringLiteral("metrics.json")), run.result, run.summaries, true);
    writeResultFile(dir.filePath(QStringLiteral("recordings.csv")), run.result, run.summaries, false);

    QString shapes = csvRecord({QStringLiteral("key"), QStringLiteral("prediction"), QStringLiteral("shape"), QStringLiteral("rmse"),
                                QStringLiteral("mae"), QStringLiteral("r2"), QStringLiteral("pearson"), QStringLiteral("precision"),
                                QStringLiteral("recall"), QStringLiteral("frames")});
    for (const RecordingMetrics &m : run.result.recordings)
        for (const ChannelScores &c : m.channels)
            shapes += csvRecord({m.key.text, m.predictionSet, c.name, csvNumber(c.scores.rmse), csvNumber(c.scores.mae),
                                  csvNumber(c.scores.r2), csvNumber(c.scores.pearson), csvNumber(c.scores.precision),
                                  csvNumber(c.scores.recall), QString::number(c.scores.values)});
    writeFileAtomically(dir.filePath(QStringLiteral("shapes.csv")), shapes.toUtf8());

    QString summary = QStringLiteral("prediction,group_by,group,average,recordings,frames,rmse,mae,r2,cosine,precision,recall\n");
    auto line = [&](const QString &set, const QString &by, const QString &group, const QString &average, const Summary &s, const Scores &v) {
        QStringList f = {set, by, group, average, QString::number(s.recordings), QString::number(s.frames)};
        for (Metric m : kRecordingMetrics)
            f << csvNumber(metricValue(v, m));
        summary += csvRecord(f);
    };
    for (const SetSummary &s : run.summaries) {
        line(s.predictionSet, QStringLiteral("all"), QString(), QStringLiteral("paper_mean"), s.all, s.all.mean);
        line(s.predictionSet, QStringLiteral("all"), QString(), QStringLiteral("frame_weighted"), s.all, s.all.frameWeighted);
        line(s.predictionSet, QStringLiteral("all"), QString(), QStringLiteral("ci_low"), s.all, s.all.ciLow);
        line(s.predictionSet, QStringLiteral("all"), QString(), QStringLiteral("ci_high"), s.all, s.all.ciHigh);
        for (const GroupSummary &g : s.groups) {
            line(s.predictionSet, g.by, g.value, QStringLiteral("paper_mean"), g.summary, g.summary.mean);
            line(s.predictionSet, g.by, g.value, QStringLiteral("frame_weighted"), g.summary, g.summary.frameWeighted);
        }
    }
    writeFileAtomically(dir.filePath(QStringLiteral("summary.csv")), summary.toUtf8());

    if (!run.labels.empty()) {
        QString labels = QStringLiteral("prediction,label,recordings,frames,rmse,mae,r2,cosine,precision,recall\n");
        for (const LabelSummary &l : run.labels) {
            QStringList f = {l.predictionSet, l.label, QString::number(l.recordings), QString::number(l.frames)};
            for (Metric m : kRecordingMetrics)
                f << csvNumber(metricValue(l.mean, m));
            labels += csvRecord(f);
        }
        writeFileAtomically(dir.filePath(QStringLiteral("labels.csv")), labels.toUtf8());
    }

    if (!o.lag.empty())
        align::writeLagTable(dir.filePath(QStringLiteral("lag.csv")), o.lag);
    if (o.video) {
        writeFileAtomically(dir.filePath(QStringLiteral("video.csv")), toCsv(*o.video).toUtf8());
        writeFileAtomically(dir.filePath(QStringLiteral("video.json")), QJsonDocument(toJson(*o.video)).toJson());
    }
    writeFileAtomically(dir.filePath(QStringLiteral("provenance.json")), QJsonDocument(toJson(provenance)).toJson());
}

}  // namespace aubs::report
