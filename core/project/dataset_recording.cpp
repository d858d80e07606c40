#include "core/project/dataset_recording.h"

#include "core/annotation/annotation_json.h"
#include "core/annotation/eaf.h"

#include <QCoreApplication>

namespace aubs {

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::DatasetRecording)
};

}  // namespace

Project datasetRecordingProject(const metrics::PairedRecording &pair, const QStringList &predictionSets,
                                const QString &annotationFile)
{
    Project project;
    project.recording.key = pair.key;
    RecordingTrack gt = readRecordingTrack(pair.groundTruth);
    gt.name = Text::tr("ground truth");
    gt.role = TrackRole::GroundTruth;
    project.recording.tracks.push_back(std::move(gt));
    for (int s = 0; s < predictionSets.size(); ++s) {
        if (pair.predictions.value(s).isEmpty())
            continue;
        RecordingTrack p = readRecordingTrack(pair.predictions[s]);
        p.name = predictionSets[s];
        p.role = TrackRole::Prediction;
        project.recording.tracks.push_back(std::move(p));
    }
    if (!annotationFile.isEmpty())
        project.annotations = annotation::toJson(annotation::readEaf(annotationFile));
    return project;
}

}  // namespace aubs
