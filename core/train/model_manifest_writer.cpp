#include "core/train/model_manifest_writer.h"

#include "core/io/atomic_write.h"
#include "core/model/vocabulary.h"

#include <QJsonDocument>

namespace aubs::train {

QJsonObject manifestJson(const TrainedModel &model)
{
    const TrainingProvenance &t = model.training;
    QJsonArray fractions;
    for (double f : t.splitOptions.fractions)
        fractions.append(f);
    QJsonObject split = splitToJson(t.split);
    split.insert(QStringLiteral("source"), t.splitSource);
    if (t.splitSource == QLatin1String("paper") || t.splitSource == QLatin1String("participant")) {
        split.insert(QStringLiteral("seed"), QString::number(t.splitOptions.seed));  // a string: JSON numbers lose 64-bit seeds
        split.insert(QStringLiteral("fractions"), fractions);
        split.insert(QStringLiteral("by"), t.splitOptions.by == SplitBy::Participant ? QStringLiteral("participant")
                                                                                     : QStringLiteral("recording"));
    }
    const QJsonObject training{
        {QStringLiteral("data"), QJsonObject{{QStringLiteral("kind"), t.dataKind},
                                             {QStringLiteral("folders"), QJsonArray::fromStringList(t.dataSources)}}},
        {QStringLiteral("split"), split},
        {QStringLiteral("hyperparameters"), t.hyperparameters},
        {QStringLiteral("epochs"), t.epochs},
        {QStringLiteral("kept_epoch"), t.keptEpoch},
        {QStringLiteral("kept_rule"), t.keptRule},
        {QStringLiteral("test_metrics"), t.testMetrics},
        {QStringLiteral("seconds"), t.seconds},
        {QStringLiteral("finished_at"), t.finishedAt},
        {QStringLiteral("aubs_version"), QStringLiteral(AUBS_VERSION)}};
    return QJsonObject{
        {QStringLiteral("format"), QStringLiteral("aubsmodel")},
        {QStringLiteral("version"), 1},
        {QStringLiteral("name"), model.name},
        {QStringLiteral("architecture"), QStringLiteral("GRUNetPack")},
        {QStringLiteral("weights"), model.weightsFile},
        {QStringLiteral("description"), model.description},
        // What core/infer/prediction.h applies to an OpenFace track: the training inputs' preparation.
        {QStringLiteral("input"), QJsonObject{{QStringLiteral("channels"), QJsonArray::fromStringList(vocab::openFaceIntensityAus())},
                                              {QStringLiteral("scale"), 0.2},
                                              {QStringLiteral("preprocessing"), QStringLiteral("moving_average")},
                                              {QStringLiteral("window"), 6}}},
        {QStringLiteral("output"), QJsonObject{{QStringLiteral("channels"), QJsonArray::fromStringList(vocab::arkitLiveLinkOrder())}}},
        {QStringLiteral("rate_hz"), 60},
        {QStringLiteral("training"), training}};
}

void writeModelManifest(const QString &path, const TrainedModel &model)
{
    writeFileAtomically(path, QJsonDocument(manifestJson(model)).toJson(QJsonDocument::Indented));
}

}  // namespace aubs::train
