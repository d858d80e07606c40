#include "widgets/curves/span_readout.h"

#include "core/annotation/metrics_windows.h"

#include "widgets/metrics/recording_evaluation.h"
#include "widgets/session/session.h"
#include "widgets/session/track_style.h"

#include <cmath>

namespace aubs {

namespace {

QString number(double v, int decimals = 4)
{
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

// The value a track's curve shows at clock time t: its sample at or before t (as the avatar and
// the video show it), NaN where the track has not started, has the channel not, or the sample is
// invalid.
double valueAt(const RecordingTrack &rt, int channel, double t)
{
    const Track &track = *rt.track;
    const double local = t - rt.offsetSeconds;
    if (track.isEmpty() || local < track.startTime())
        return NAN;
    const int s = track.sampleAtOrBefore(local);
    return s >= 0 && track.isValid(s) ? double(track.channelData(channel)[s]) : NAN;
}

}  // namespace

QString SpanReadout::html(const Session &session, double a, double b, const QStringList &channels)
{
    QString h = QStringLiteral("<b>A</b> %1 s &nbsp; <b>B</b> %2 s &nbsp; <b>Δt</b> %3 s")
                    .arg(number(a, 3), number(b, 3), number(b - a, 3));
    h += QStringLiteral("<table cellspacing=\"0\" cellpadding=\"2\"><tr><th align=\"left\">%1</th><th align=\"left\">%2</th>"
                        "<th align=\"right\">A</th><th align=\"right\">B</th><th align=\"right\">Δ</th></tr>")
             .arg(tr("curve"), tr("track"));
    for (const QString &channel : channels)
        for (int t = 0; t < session.trackCount(); ++t) {
            const RecordingTrack &rt = session.track(t);
            const int c = rt.track ? rt.track->channelIndex(channel) : -1;
            if (c < 0)
                continue;
            const double va = valueAt(rt, c, a), vb = valueAt(rt, c, b);
            h += QStringLiteral("<tr><td>%1</td><td><span style=\"color:%2\">&#9632;</span> %3</td><td align=\"right\">%4</td>"
                                "<td align=\"right\">%5</td><td align=\"right\">%6</td></tr>")
                     .arg(channel.toHtmlEscaped(), trackColour(session, t).name(), rt.name.toHtmlEscaped(), number(va),
                          number(vb), number(vb - va));
        }
    h += QStringLiteral("</table>");

    metrics::MetricOptions options;
    options.align.mode = metrics::CompareMode::Time;
    QString why;
    std::optional<metrics::MetricsRequest> request = sessionRequest(session, options, {}, &why);
    if (!request)
        return h + QStringLiteral("<br>") + why.toHtmlEscaped();
    // The span as one window on the ground truth's own clock, as the annotation windows are given.
    const RecordingTrack *gt = session.recording().firstOfRole(TrackRole::GroundTruth);
    const double shift = gt ? gt->offsetSeconds : 0.0;
    for (metrics::PairedRecording &r : request->paired->recordings) {
        r.restrictToWindows = true;
        // From A up to B, B excluded, as an annotation window.
        r.windows = annotation::toMetricsIntervals({{std::min(a, b) - shift, std::max(a, b) - shift}});
    }
    const RecordingEvaluation evaluation = evaluateRecording(*request);
    h += QStringLiteral("<br><b>%1</b><table cellspacing=\"0\" cellpadding=\"2\"><tr><th align=\"left\">%2</th>"
                        "<th align=\"left\">%3</th><th align=\"right\">%4</th><th align=\"right\">RMSE</th>"
                        "<th align=\"right\">R²</th><th align=\"right\">MAE</th></tr>")
             .arg(tr("Metrics of the span A–B (time mode)"), tr("prediction"), tr("shape"), tr("frames"));
    for (const metrics::RecordingMetrics &m : evaluation.results) {
        h += QStringLiteral("<tr><td>%1</td><td>%2</td><td align=\"right\">%3</td><td align=\"right\">%4</td>"
                            "<td align=\"right\">%5</td><td align=\"right\">%6</td></tr>")
                 .arg(m.predictionSet.toHtmlEscaped(), tr("pooled"), QString::number(m.frames), number(m.overall.rmse),
                      number(m.overall.r2, 3), number(m.overall.mae));
        for (const metrics::ChannelScores &c : m.channels)
            if (channels.contains(c.name))
                h += QStringLiteral("<tr><td></td><td>%1</td><td></td><td align=\"right\">%2</td><td align=\"right\">%3</td>"
                                    "<td align=\"right\">%4</td></tr>")
                         .arg(c.name.toHtmlEscaped(), number(c.scores.rmse), number(c.scores.r2, 3), number(c.scores.mae));
    }
    h += QStringLiteral("</table>");
    for (const QString &p : evaluation.problems)
        h += p.toHtmlEscaped() + QStringLiteral("<br>");
    return h;
}

}  // namespace aubs
