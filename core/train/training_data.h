#pragma once
// The data a GRUNetPack is trained on, exactly as inference prepares its input
// (core/infer/prediction.h), so a trained model runs through `aubs infer` unchanged:
// inputs the 17 OpenFace AU intensities (OpenFace's order) / 5 with the paper's 6-frame trailing
// moving average, targets the 52 ARKit blend shapes (Live Link Face order) with the same average,
// frames paired by index after the paper's lag correction (core/align/paper_correction.h).
//
// Two sources:
// - the corrected pairs `aubs lag --export-aligned DIR` writes: DIR/au/<key>.csv and
//   DIR/ground_truth/<key>.csv, read as they are (already scaled, smoothed and lag-corrected;
//   nothing is applied twice);
// - OpenFace and ARKit folders, paired by key as the lag table pairs them, each pair measured
//   with the paper's lag method and corrected on the way, outliers (frame counts differing by
//   more than 60) left out as the paper did.
//
// Invalid frames (OpenFace success = 0 or low confidence, Live Link Face rows without values)
// are used as read, as the paper did: their values go in like any other. A value that is not a
// number (NaN, an empty cell) cannot be trained on and is a FileError naming the file, line and
// column (or frame). Every set is held once, as float32.

#include "core/infer/network.h"
#include "core/train/gru_trainer.h"
#include "core/train/split.h"

#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <vector>

namespace aubs::train {

struct TrainingPair {
    QString key;                // <participant>!<volume>!<script>
    infer::FrameMatrix input;   // 17 x T
    infer::FrameMatrix target;  // 52 x T
    QString inputPath, targetPath;
};

struct TrainingData {
    QStringList sources;              // the folders read, for the manifest
    std::vector<TrainingPair> pairs;  // sorted by key
    QStringList notes;                // what was left out and why (outliers, unpaired files)
    qint64 frames() const;
    QStringList keys() const;
    const TrainingPair *find(const QString &key) const;
};

using DataProgress = std::function<void(qsizetype done, qsizetype total)>;

struct DataOptions {
    int jobs = 1;
    DataProgress progress;                 // called from the reading threads, serialised
    const std::atomic_bool *cancel = nullptr;  // checked between files
};

// Thrown when DataOptions::cancel became true.
struct DataCancelled {};

// Reads DIR/au/<key>.csv and DIR/ground_truth/<key>.csv. Throws FileError naming the file for a
// folder without them, a key with only one of its two files, an input file whose columns are
// not the 17 AU intensities or a ground truth whose are not the 52 blend shapes, a NaN or
// non-numeric cell, a pair whose two files differ in frames, fewer frames than the 6-frame
// moving average the export applies, or no pair at all.
TrainingData readPairsFolder(const QString &dir, const DataOptions &options = {});

// Reads OpenFace files and ARKit captures (the paper's names: KeyPattern::paper() and
// align::paperArkitKeyPattern()), pairs, measures and corrects them as `aubs lag
// --export-aligned` does. Unpaired files and outliers are notes; a pair that cannot be read or
// corrected (a missing channel, a track shorter than the smoothing window) is a FileError.
TrainingData readOpenFaceArkit(const QString &openFaceDir, const QString &arkitDir, const DataOptions &options = {});

// The parts of a split as the trainer takes them, each sequence in the split's order beside its
// pair's key and files (the matrices moved out of the data, so the set stays held once).
struct SplitPart {
    std::vector<TrainingSequence> sequences;
    QStringList keys;
    QStringList inputPaths, targetPaths;
    qint64 frames() const;
};
struct SplitData {
    SplitPart train, validation, test;
};
// Throws FileError naming splitPath when the split names keys the data lacks (the first few and
// their number); recordings the split does not name are left out (and freed).
SplitData takeSplit(TrainingData &&data, const Split &split, const QString &splitPath);

}  // namespace aubs::train
