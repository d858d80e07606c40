#pragma once
// The .aubsmodel manifest of a trained model: the part core/infer/model.h reads (format,
// version 1, architecture, the .pth beside it, the inputs as inference prepares them, the 52
// outputs, the rate), so `aubs infer --model M.aubsmodel` runs it unchanged, and a "training"
// object with what the checkpoint lacks: the data folders, the keys of each part of the split
// and how it was made, the hyperparameters and seed, the epoch kept and why, every epoch's
// losses, the test metrics, the time taken. docs/training-workflow.md lists the fields.

#include "core/train/split.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace aubs::train {

struct TrainingProvenance {
    QStringList dataSources;  // absolute folders: the pairs folder, or the OpenFace and ARKit folders
    QString dataKind;         // "pairs" or "openface+arkit"
    QString splitSource;      // "paper", "participant" or the --split file's path
    SplitOptions splitOptions;  // how splitKeys made it (ignored for a file)
    Split split;
    QJsonObject hyperparameters;  // the trainer's options, by name (hidden, batch_size, loss, lr, ...)
    QJsonArray epochs;            // per epoch: {epoch, train_loss, validation_loss, learning_rate, seconds}
    int keptEpoch = 0;            // 1-based
    QString keptRule;             // "best validation loss" or "last epoch (the paper's notebook)"
    QJsonObject testMetrics;      // core/metrics' summary of the test part
    double seconds = 0;           // wall time of the whole run
    QString finishedAt;           // ISO 8601, UTC
};

struct TrainedModel {
    QString name;         // shown in the studio's model list
    QString description;
    QString weightsFile;  // the .pth, relative to the manifest's folder (normally beside it)
    TrainingProvenance training;
};

QJsonObject manifestJson(const TrainedModel &model);
// Writes it atomically (core/io/atomic_write.h). Throws FileError.
void writeModelManifest(const QString &path, const TrainedModel &model);

}  // namespace aubs::train
