#pragma once
// One recording of a paired data set as a project to open in the studio: its ground truth, the
// file of every prediction set that has it (each track named after its set) and, when an ELAN
// file belongs to it, its annotations. Reads the files, so the dataset panel calls it on a
// worker thread.

#include "core/metrics/pairing.h"
#include "core/project/project.h"

namespace aubs {

// annotationFile: the recording's .eaf, or empty. Throws FileError when a file cannot be read.
Project datasetRecordingProject(const metrics::PairedRecording &recording, const QStringList &predictionSets,
                                const QString &annotationFile);

}  // namespace aubs
