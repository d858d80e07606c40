#pragma once
// The paper's lag correction (preprocessing_and_giga_dataset.ipynb, low_pass_filter_and_lag_slicing)
// and the export of the corrected pair in the paper's layout, so a training set can be rebuilt.

#include "core/model/track.h"

#include <QString>
#include <QStringList>

namespace aubs::align {

struct AlignedPair {
    Track reference;  // the 17 OpenFace intensities AUxx_r / 5, in OpenFace's order
    Track target;     // the 52 ARKit blend shapes in Live Link Face order
};

// As the paper: AU intensities divided by 5; a 6-sample trailing moving average with mean fill
// on every column of both tracks; the first |maxLag| target rows dropped whatever the sign of
// maxLag (the paper's choice: a positive lag would call for dropping reference rows instead);
// then the longer track cut at the end to the shorter's length. Frames stay paired by index.
// Throws FileError naming the track's file when a channel is missing or nothing is left.
AlignedPair paperCorrection(const Track &openFace, const Track &arkit, int maxLag, int window = 6);

// Writes <dir>/ground_truth/<key>.csv (52 PascalCase columns, the layout of the paper's
// whole_test_dataset files) and <dir>/au/<key>.csv (AU01_r ... AU45_r, the model's input),
// no index or time column, float32 values in their shortest exact form. Throws FileError.
void writePaperPair(const QString &dir, const QString &key, const AlignedPair &pair);
// The two files writePaperPair writes: ground_truth/<key>.csv and au/<key>.csv under dir.
QStringList paperPairFiles(const QString &dir, const QString &key);

}  // namespace aubs::align
