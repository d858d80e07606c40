#pragma once
// Annotations as evaluation windows of a metrics run over many recordings: each recording's ELAN
// file (found by the recording's key, as predictions are) gives the windows where the included
// tiers/labels hold minus the excluded ones, and, for a "by label" tier, one window set per label
// (within those windows). Annotation times are taken on the ground-truth track's clock.

#include "core/annotation/intervals.h"
#include "core/metrics/pairing.h"

#include <QHash>
#include <functional>

namespace aubs::annotation {

struct WindowRequest {
    QString annotationsPath;                // an .eaf file (one recording) or a folder of <key>.eaf
    KeyPattern pattern = KeyPattern::paper();  // how keys are read from the .eaf file names
    std::vector<LabelSelection> include;    // empty: the whole recording
    std::vector<LabelSelection> exclude;
    QString byLabelTier;                    // empty: no per-label scores

    bool restricts() const { return !include.empty() || !exclude.empty(); }
};

// Key text -> path of every .eaf under folder whose name the pattern matches (the dataset panel
// and annotationWindows find a recording's annotations this way).
QHash<QString, QString> eafFilesByKey(const QString &folder, const KeyPattern &pattern);

// A function for metrics::MetricsRequest::attachWindows. Reads each .eaf when its recording comes;
// throws FileError (naming the .eaf) for an unreadable file, a tier it lacks, or, when the
// request restricts, a recording without a file; with only byLabelTier, a recording without a
// file is scored whole and gets no label rows. Throws FileError at once when the path is missing.
std::function<void(metrics::PairedRecording &)> annotationWindows(const WindowRequest &request);

// The windows of one recording from its annotations (what the function above sets).
void setWindows(metrics::PairedRecording &recording, const AnnotationSet &set, const WindowRequest &request);

}  // namespace aubs::annotation
