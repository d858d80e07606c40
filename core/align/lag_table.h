#pragma once
// The batch lag table: OpenFace and ARKit files paired by recording key, one lag per pair, in
// the layout of the paper's AU26_r-JawOpen-lagMeasure.csv.

#include "core/align/lag_estimator.h"
#include "core/model/recording.h"

#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <vector>

namespace aubs::align {

// The paper's ARKit naming: <participant>_<ita|vowel>_<volume>_<script>_whole.csv (found under
// <participant>/csv_whole/individual/). The OpenFace side uses KeyPattern::paper().
KeyPattern paperArkitKeyPattern();

// What pairs two files: "<participant>!<volume>!<script>" when the pattern captured any of those
// groups, else the key text (the `key` group or the whole match).
QString pairingKey(const RecordingKey &key);

struct LagPairFiles {
    QString key;          // pairing key
    RecordingKey parts;   // from the OpenFace file name
    QString openFacePath;
    QString arkitPath;
};

struct Pairing {
    std::vector<LagPairFiles> pairs;  // sorted by key
    QStringList unpairedOpenFace;     // paths with no ARKit partner
    QStringList unpairedArkit;
    QStringList ignored;              // .csv files whose names match neither pattern
    QStringList duplicates;           // a second file for a key already taken (first one kept)
};

// Lists *.csv under both folders recursively and pairs them by key.
Pairing pairLagFiles(const QString &openFaceDir, const QString &arkitDir, const KeyPattern &openFacePattern,
                     const KeyPattern &arkitPattern);

struct LagRow {
    LagPairFiles files;
    QString participantId;     // the paper: the participant's folder name
    QString blendshapeScriptId; // the paper: the ARKit file name up to its last '_'
    LagEstimate estimate;
    bool outlier = false;      // |n_frames_OF - n_frame_ARKIT| > 60 (the paper's rule)
    QString error;             // non-empty when the pair could not be measured
};

// The paper's outlier rule.
constexpr int kOutlierFrameDifference = 60;

struct LagBatchOptions {
    LagOptions lag = paperPreset();
    QString exportAlignedDir;  // non-empty: also write the paper's corrected pair (writePaperPair)
    int jobs = 1;
};

using LagProgress = std::function<void(qsizetype done, qsizetype total, const QString &key)>;

// Reads each pair with readTrack and measures it, on `jobs` threads. Rows come back in input
// order; a pair that fails carries its error (FileError text) instead of stopping the batch.
// Stops early (rows left with error "cancelled") when cancel becomes true.
std::vector<LagRow> computeLagTable(const std::vector<LagPairFiles> &pairs, const LagBatchOptions &options,
                                    const LagProgress &progress = {}, const std::atomic_bool *cancel = nullptr);

// One row of the table for one pair (what computeLagTable runs per pair).
LagRow computeLagRow(const LagPairFiles &pair, const LagBatchOptions &options);

// The table as CSV: participant_id, blendshape_scriptID, average_frame_rate_OF,
// average_frame_rate_ARKIT, n_frames_OF, n_frame_ARKIT, max_lag, delay_ms, max_corr (the paper's
// columns; delay_ms holds seconds as in the paper), then outlier (0/1); with confidence also
// offset_s, peak_ncc, peak_ratio. Rows with an error are left out. Throws FileError.
// Written atomically (core/io/atomic_write.h).
void writeLagTable(const QString &path, const std::vector<LagRow> &rows, bool confidence = false);
QString lagTableText(const std::vector<LagRow> &rows, bool confidence = false);

// Reads a lag table back (for the report's lag summary): max_lag, delay_ms and max_corr are
// required, the paper's other columns and outlier are kept when present (files and error are
// empty). Throws FileError naming the file, line and column.
std::vector<LagRow> readLagTable(const QString &path);

}  // namespace aubs::align
