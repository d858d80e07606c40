#pragma once
// Pairs ground-truth files with the prediction files of one or more prediction sets by recording
// key. A path is a file or a folder (searched recursively for .csv, .npy and .json files); keys
// come from the file names through a KeyPattern (default: the paper's, so `<key>.csv` pairs with
// `_pred_<key>.csv`). Files whose name does not match, keys without a partner and keys found
// twice are reported, never silently dropped.

#include "core/metrics/alignment.h"
#include "core/model/recording.h"

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace aubs::metrics {

struct PredictionSource {
    QString name;  // shown in tables and legends
    QString path;  // file or folder
    std::optional<KeyPattern> pattern;  // default: the ground truth's pattern
};

struct PairingInput {
    QString groundTruthPath;
    KeyPattern groundTruthPattern = KeyPattern::paper();
    std::vector<PredictionSource> predictions;
};

struct PairedRecording {
    RecordingKey key;
    QString groundTruth;
    QStringList predictions;  // one per prediction set, in set order; empty when that set lacks it
    // Windows on the ground-truth clock that a caller attaches (from annotations: see
    // core/annotation/recording_windows.h). restrictToWindows: only frames inside `windows`
    // count, and none inside means nothing to score. labelWindows: one extra pooled score per
    // named set of windows (per label of a tier), within the restriction when there is one.
    bool restrictToWindows = false;
    std::vector<Interval> windows;
    std::vector<std::pair<QString, std::vector<Interval>>> labelWindows;
    // Optional, from a caller that holds the recording in memory (the studio's session): the
    // tracks as edited (a rate override re-times them), used instead of reading the files above,
    // and each prediction's offset relative to the ground truth on the recording's clock (seconds
    // added to its times in time mode, beside MetricOptions' own). Parallel to `predictions`.
    std::shared_ptr<const Track> groundTruthTrack;
    std::vector<std::shared_ptr<const Track>> predictionTracks;
    std::vector<double> predictionOffsets;
};

struct Pairing {
    QStringList predictionSets;
    std::vector<PairedRecording> recordings;  // keys with ground truth and at least one prediction, sorted by key
    QStringList unpairedGroundTruth;          // ground-truth files no set predicts
    std::vector<QStringList> unpairedPredictions;  // per set: prediction files without ground truth
    QStringList unmatchedNames;               // files whose names the pattern does not match
    QStringList duplicateKeys;                // "key: file1, file2" for a key found twice in one side
};

// Throws FileError when a path does not exist.
Pairing pairFiles(const PairingInput &input);

// The files pairFiles would consider under path (the file itself, or the folder's track files).
QStringList trackFilesUnder(const QString &path);

}  // namespace aubs::metrics
