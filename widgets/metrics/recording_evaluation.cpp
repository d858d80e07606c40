#include "widgets/metrics/recording_evaluation.h"

#include "core/annotation/annotation_json.h"
#include "core/annotation/intervals.h"
#include "core/annotation/metrics_windows.h"
#include "core/io/file_error.h"
#include "core/project/project.h"
#include "widgets/session/session.h"

#include <QCoreApplication>

namespace aubs {

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::RecordingEvaluation)
};

// The restriction's windows on the recording's clock. Throws std::invalid_argument (unknown tier)
// or FileError (annotations that do not read).
annotation::IntervalList clockWindows(const Session &session, const RecordingTrack &groundTruth,
                                      const AnnotationRestriction &restriction)
{
    const Recording &rec = session.recording();
    const QJsonObject &json = session.project().annotations;
    const annotation::AnnotationSet set =
        json.isEmpty() ? annotation::AnnotationSet{} : annotation::fromJson(json, session.projectPath());
    annotation::LabelSelection selection{restriction.tier, {}};
    if (!restriction.label.isEmpty())
        selection.labels << restriction.label;
    const std::vector<annotation::LabelSelection> none, one{selection};
    return annotation::evaluationWindows(set, restriction.exclude ? none : one, restriction.exclude ? one : none,
                                         rec.startTime(),
                                         // the span's last frame lasts one period: keep it inside
                                         rec.endTime() + annotation::samplePeriod(*groundTruth.track));
}

}  // namespace

QString selectionName(const AnnotationRestriction &r)
{
    return r.label.isEmpty() ? r.tier : r.tier + QStringLiteral(": ") + r.label;
}

std::optional<metrics::MetricsRequest> sessionRequest(const Session &session, const metrics::MetricOptions &options,
                                                      const AnnotationRestriction &restriction, QString *why)
{
    const Recording &rec = session.recording();
    const RecordingTrack *gt = rec.firstOfRole(TrackRole::GroundTruth);
    if (!gt || !gt->track) {
        *why = Text::tr("No ground-truth track: add one (or set a track's role to ground truth).");
        return std::nullopt;
    }
    metrics::Pairing pairing;
    metrics::PairedRecording r;
    r.key = rec.key;
    r.groundTruth = trackPath(*gt);
    r.groundTruthTrack = gt->track;
    for (const RecordingTrack *p : rec.ofRole(TrackRole::Prediction)) {
        if (!p->track)
            continue;
        QString name = p->name;
        for (int i = 2; pairing.predictionSets.contains(name); ++i)
            name = QStringLiteral("%1 (%2)").arg(p->name).arg(i);
        pairing.predictionSets << name;
        r.predictions << trackPath(*p);
        r.predictionTracks.push_back(p->track);
        // Time mode compares on the clock: the prediction shifted by its offset relative to the
        // ground truth's. Paper mode pairs frames by index, as the paper, so offsets do not enter.
        r.predictionOffsets.push_back(p->offsetSeconds - gt->offsetSeconds);
    }
    if (pairing.predictionSets.isEmpty()) {
        *why = Text::tr("No prediction track to compare with the ground truth.");
        return std::nullopt;
    }
    if (!restriction.tier.isEmpty()) {
        try {
            annotation::IntervalList windows = clockWindows(session, *gt, restriction);
            // core/metrics takes windows on the ground truth's own clock.
            for (auto &[start, end] : windows) {
                start -= gt->offsetSeconds;
                end -= gt->offsetSeconds;
            }
            r.restrictToWindows = true;
            r.windows = annotation::toMetricsIntervals(windows);
        } catch (const std::invalid_argument &e) {
            *why = QString::fromUtf8(e.what());
            return std::nullopt;
        } catch (const FileError &e) {
            *why = e.toString();
            return std::nullopt;
        }
        if (r.windows.empty()) {
            *why = Text::tr("The annotation selection (%1) leaves no time to score.").arg(selectionName(restriction));
            return std::nullopt;
        }
    }
    pairing.recordings.push_back(std::move(r));
    metrics::MetricsRequest request;
    request.paired = std::move(pairing);
    request.options = options;
    return request;
}

RecordingEvaluation evaluateRecording(const metrics::MetricsRequest &request)
{
    RecordingEvaluation out;
    metrics::MetricsRequest quick = request;
    quick.bootstrap.resamples = 0;
    try {
        metrics::MetricsRun run = metrics::runMetrics(quick, {});
        out.results = std::move(run.result.recordings);
        for (const metrics::FileFailure &f : run.result.failures)
            out.problems << f.message;
    } catch (const FileError &e) {
        out.problems << e.toString();
    }
    return out;
}

}  // namespace aubs
