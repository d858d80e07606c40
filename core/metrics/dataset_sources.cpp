#include "core/metrics/dataset_sources.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace aubs {

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::DatasetSources)
};

bool isPredictionName(const QString &path)
{
    return QFileInfo(path).fileName().startsWith(QLatin1String("_pred_"));
}

}  // namespace

metrics::PredictionSource predictionFolder(const QString &folder, const QStringList &taken)
{
    const QString base = QDir(folder).dirName();
    QString name = base;
    for (int i = 2; taken.contains(name); ++i)
        name = QStringLiteral("%1 (%2)").arg(base).arg(i);
    return {name, folder, {}};
}

DatasetSources sourcesInFolder(const QString &folder)
{
    const QDir dir(folder);
    if (!dir.exists())
        throw FileError(folder, Text::tr("no such folder"));
    DatasetSources out;
    QStringList groundTruth, names;
    for (const QString &sub : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
        const QString path = dir.filePath(sub);
        const QStringList files = metrics::trackFilesUnder(path);
        if (files.isEmpty())
            continue;
        const auto predictions = std::count_if(files.begin(), files.end(), isPredictionName);
        if (predictions * 2 > files.size()) {
            out.predictions.push_back(predictionFolder(path, names));
            names << out.predictions.back().name;
        } else {
            groundTruth << path;
        }
    }
    if (groundTruth.size() != 1 || out.predictions.empty())
        throw FileError(folder, Text::tr("expected one ground-truth folder and prediction folders (files named _pred_<key>) "
                                   "beside it; found %1 ground-truth and %2 prediction folders. Choose the folders "
                                   "one by one instead.")
                                    .arg(groundTruth.size())
                                    .arg(out.predictions.size()));
    out.groundTruth = groundTruth.front();
    return out;
}

}  // namespace aubs
