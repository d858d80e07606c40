#pragma once
// Where a data set's files are: a ground-truth folder and one or more prediction folders (each a
// prediction set). Opening one folder finds them among its subfolders as the paper's repository
// lays them out: a folder of `_pred_<key>.csv` files is a prediction set named after the folder,
// and the one folder of other track files is the ground truth (whole_test_dataset beside
// GRUNetPack_RMSELoss_whole). Reads folders: the dataset panel runs it on its worker thread.

#include "core/metrics/pairing.h"

namespace aubs {

struct DatasetSources {
    QString groundTruth;
    std::vector<metrics::PredictionSource> predictions;
    bool isEmpty() const { return groundTruth.isEmpty() || predictions.empty(); }
};

// Throws FileError naming the folder when it does not hold one ground-truth folder and at least
// one prediction folder.
DatasetSources sourcesInFolder(const QString &folder);

// A prediction set for a folder, named after it; the name is made unique among `taken`.
metrics::PredictionSource predictionFolder(const QString &folder, const QStringList &taken);

}  // namespace aubs
