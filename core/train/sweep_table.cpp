#include "core/train/sweep_table.h"

#include "core/io/file_error.h"
#include "core/train/json_file.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>

namespace aubs::train {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::train::SweepTable)
};

QJsonObject readManifest(const QString &path)
{
    const QJsonDocument doc = readJsonFile(path, 16 << 20);
    const QJsonObject training = doc.object().value(QLatin1String("training")).toObject();
    if (training.value(QLatin1String("test_metrics")).toObject().isEmpty())
        throw FileError(path, Text::tr("no \"training\" record with test metrics: not a model aubs train wrote"));
    QJsonObject row = training.value(QLatin1String("hyperparameters")).toObject();
    row.insert(QStringLiteral("network"), doc.object().value(QLatin1String("architecture")).toString());
    row.insert(QStringLiteral("name"), doc.object().value(QLatin1String("name")).toString());
    row.insert(QStringLiteral("test"), training.value(QLatin1String("test_metrics")));
    return row;
}

}  // namespace

QString sweepTableText(const QStringList &manifests)
{
    const QStringList header{Text::tr("configuration"), Text::tr("network"), Text::tr("scheduler"), Text::tr("batch size"), Text::tr("hidden size"),
                             Text::tr("patience"), Text::tr("R2"), Text::tr("RMSE"), Text::tr("activation precision"), Text::tr("recall")};
    QList<QStringList> rows{header};
    for (const QString &path : manifests) {
        const QJsonObject r = readManifest(path);
        const QJsonObject t = r.value(QLatin1String("test")).toObject();
        auto metric = [&](const char *k) { return QString::number(t.value(QLatin1String(k)).toDouble(), 'f', 4); };
        rows << QStringList{r.value(QLatin1String("name")).toString(), r.value(QLatin1String("network")).toString(),
                            r.value(QLatin1String("scheduler")).toString(), QString::number(r.value(QLatin1String("batch_size")).toInt()),
                            QString::number(r.value(QLatin1String("hidden")).toInt()), QString::number(r.value(QLatin1String("patience")).toInt()),
                            metric("r2"), metric("rmse"), metric("precision"), metric("recall")};
    }
    std::vector<qsizetype> width(size_t(header.size()), 0);
    for (const QStringList &row : rows)
        for (qsizetype c = 0; c < row.size(); ++c)
            width[size_t(c)] = std::max(width[size_t(c)], row[c].size());
    QString text;
    for (const QStringList &row : rows) {
        QStringList cells;
        for (qsizetype c = 0; c < row.size(); ++c)
            cells << (c < 3 ? row[c].leftJustified(width[size_t(c)]) : row[c].rightJustified(width[size_t(c)]));
        text += cells.join(QStringLiteral("  ")) + QLatin1Char('\n');
    }
    return text;
}

}  // namespace aubs::train
