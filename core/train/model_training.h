#pragma once
// One training from data folders to a model on disk, what `aubs train` and the studio's Training
// panel both run: read the data (training_data.h), split it (split.h), train (training_run.h)
// with the whole state saved atomically after every epoch so that a killed run resumes to the
// same weights, evaluate the kept weights on the test part with core/metrics, and write the
// .pth, the .aubsmodel manifest beside it, the test metrics and the test predictions.
//
// Files, for --out DIR/NAME.pth:
//   DIR/NAME.pth                  the state_dict (torch_checkpoint_writer.h)
//   DIR/NAME.aubsmodel            the manifest (model_manifest_writer.h)
//   DIR/NAME.test-metrics.json    core/metrics' result of the test part (aubs metrics' format)
//   DIR/NAME.test-predictions/    _pred_<key>.csv of every test recording (the dataset panel's layout)
//   DIR/NAME.training/            training.state and split.json, rewritten after every epoch
// Nothing is written in place of an output until the run has finished; each file is atomic.

#include "core/metrics/aggregate.h"
#include "core/metrics/metrics_result.h"
#include "core/train/model_manifest_writer.h"
#include "core/train/training_data.h"
#include "core/train/training_run.h"

#include <QJsonObject>
#include <atomic>
#include <functional>

namespace aubs::train {

struct TrainingRequest {
    QString pairsDir;                 // corrected pairs, or:
    QString openFaceDir, arkitDir;    // OpenFace files and ARKit captures
    QString splitSpec = QStringLiteral("paper");  // "paper", "participant" or a split JSON file
    SplitOptions splitOptions;        // seed and fractions of "paper" / "participant"
    TrainingOptions options;
    QString initPath;                 // a .pth to start from (else N(0, 0.01) from options.seed)
    QString outPath;                  // NAME.pth
    QString resumeDir;                // a NAME.training folder of an interrupted run
    QString name;                     // the model's name; default "GRUNetPack H=<hidden>"
    int jobs = 1;                     // threads reading the data
};

struct TrainingCallbacks {
    DataProgress onData;
    std::function<void(const EpochRecord &record, const TrainingRun &run)> onEpoch;
    std::function<void(int batch, int batches, double batchLoss)> onBatch;
    // Called once the data is read and split: the parts' sizes, for progress and the UI.
    std::function<void(const SplitData &data)> onSplit;
    const std::atomic_bool *cancel = nullptr;
};

struct TrainingOutcome {
    bool cancelled = false;   // stopped by cancel: the state of the last finished epoch is kept
    QString stateDir;         // where it is (for resume)
    TrainedModel model;       // what the manifest holds
    metrics::MetricsResult testResult;
    metrics::Summary testSummary;
    QString modelPath, manifestPath, metricsPath, predictionsDir;
};

// The paths of the outputs for outPath.
QString manifestPathFor(const QString &outPath);
QString metricsPathFor(const QString &outPath);
QString predictionsDirFor(const QString &outPath);
QString stateDirFor(const QString &outPath);

// The trainer's options by name, for the manifest and the sweep table.
QJsonObject optionsJson(const TrainingOptions &options);

// Runs the request. Throws FileError for bad input (naming the file: data, split, --init of
// another shape, an output onto an input) and std::invalid_argument for options out of range.
TrainingOutcome trainModel(const TrainingRequest &request, const TrainingCallbacks &callbacks = {});

}  // namespace aubs::train
