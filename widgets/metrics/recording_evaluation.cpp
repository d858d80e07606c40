#include "widgets/metrics/recording_evaluation.h"

#include "core/annotation/annotation_json.h"
#include "core/annotation/metrics_windows.h"
#include "core/io/file_error.h"
#include "widgets/session/session.h"

#include <QCoreApplication>

namespace aubs {

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::RecordingEvaluation)
};

RecordingEvaluationInput::Source source(const RecordingTrack &t)
{
    return {t.name, t.track, t.offsetSeconds};
}

}  // namespace

std::optional<RecordingEvaluationInput> evaluationInput(const Session &session, const metrics::MetricOptions &options,
                                                        const AnnotationRestriction &restriction, QString *why)
{
    const Recording &rec = session.recording();
    const RecordingTrack *gt = rec.firstOfRole(TrackRole::GroundTruth);
    if (!gt || !gt->track) {
        *why = Text::tr("No ground-truth track: add one (or set a track's role to ground truth).");
        return std::nullopt;
    }
    RecordingEvaluationInput in;
    in.groundTruth = source(*gt);
    for (const RecordingTrack *p : rec.ofRole(TrackRole::Prediction))
        if (p->track)
            in.predictions.push_back(source(*p));
    if (in.predictions.empty()) {
        *why = Text::tr("No prediction track to compare with the ground truth.");
        return std::nullopt;
    }
    in.options = options;
    if (!restriction.tier.isEmpty()) {
        try {
            const QJsonObject &json = session.project().annotations;
            const annotation::AnnotationSet set =
                json.isEmpty() ? annotation::AnnotationSet{} : annotation::fromJson(json, session.projectPath());
            annotation::LabelSelection selection{restriction.tier, {}};
            if (!restriction.label.isEmpty())
                selection.labels << restriction.label;
            const std::vector<annotation::LabelSelection> none, one{selection};
            in.windows = annotation::evaluationWindows(set, restriction.exclude ? none : one, restriction.exclude ? one : none,
                                                       rec.startTime(),
                                                       // the span's last frame lasts one period: keep it inside
                                                       rec.endTime() + annotation::samplePeriod(*gt->track));
        } catch (const std::invalid_argument &e) {
            *why = QString::fromUtf8(e.what());
            return std::nullopt;
        } catch (const FileError &e) {
            *why = e.toString();
            return std::nullopt;
        }
    }
    return in;
}

QString selectionName(const AnnotationRestriction &r)
{
    return r.label.isEmpty() ? r.tier : r.tier + QStringLiteral(": ") + r.label;
}

std::vector<metrics::Interval> groundTruthIntervals(const RecordingEvaluationInput &in)
{
    if (!in.windows)
        return {};
    annotation::IntervalList shifted;
    for (const auto &[start, end] : *in.windows)
        shifted.emplace_back(start - in.groundTruth.offsetSeconds, end - in.groundTruth.offsetSeconds);
    return annotation::toMetricsIntervals(shifted);
}

RecordingEvaluation evaluateRecording(const RecordingEvaluationInput &in)
{
    RecordingEvaluation out;
    metrics::MetricOptions options = in.options;
    if (in.windows) {
        options.align.intervals = groundTruthIntervals(in);
        // To core/metrics no interval means "everything": say that nothing is left instead.
        if (options.align.intervals.empty()) {
            out.problems << Text::tr("The annotation selection leaves no time to score.");
            return out;
        }
    }
    for (const RecordingEvaluationInput::Source &p : in.predictions) {
        // Time mode compares on the clock: the prediction shifted by its offset relative to the
        // ground truth's. Paper mode pairs frames by index, as the paper, so offsets do not enter.
        options.align.predictionOffset = in.options.align.predictionOffset + p.offsetSeconds - in.groundTruth.offsetSeconds;
        try {
            metrics::RecordingMetrics m = metrics::evaluate(*in.groundTruth.track, *p.track, options);
            m.predictionSet = p.name;
            out.results.push_back(std::move(m));
        } catch (const std::invalid_argument &e) {
            out.problems << QStringLiteral("%1: %2").arg(p.name, QString::fromUtf8(e.what()));
        }
    }
    return out;
}

}  // namespace aubs
