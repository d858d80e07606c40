#pragma once
// A data set in the paper's layout, written into a folder for the dataset panel's tests:
// <root>/gt/<key>.csv and <root>/pred/_pred_<key>.csv with 52 blend-shape columns (camelCase
// header, no time column: 60 Hz), keys "P<p>!<volume>!S<nnnn>". Some predictions are corrupt (a
// cell that is not a number on line 4), one ground truth and one prediction have no partner.

#include "core/model/vocabulary.h"

#include <QDir>
#include <QFile>
#include <QStringList>
#include <QTest>
#include <algorithm>
#include <cmath>

namespace aubs::test {

struct GeneratedDataset {
    QString root, groundTruth, predictions;
    QStringList keys;         // every paired key, sorted
    QStringList corruptFiles; // prediction files that cannot be read
};

inline QString datasetKey(int i)
{
    static const char *volumes[] = {"high", "low", "normal", "muffled"};
    return QStringLiteral("P%1!%2!S%3").arg(i % 7).arg(QLatin1String(volumes[i % 4])).arg(i, 4, 10, QLatin1Char('0'));
}

// Value of shape c at frame f in recording i; the prediction is off by a recording-dependent bias
// and clipped at zero, so there are exact zeros (inactive) on both sides.
inline double datasetValue(int i, int f, int c, bool prediction)
{
    const double v = 0.5 * (1 + std::sin(0.3 * f + 0.7 * c + 0.01 * i)) - 0.2;
    return std::max(0.0, prediction ? v + 0.02 * ((i + c) % 5) - 0.03 : v);
}

inline void writeText(const QString &path, const QByteArray &text)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly) && f.write(text) == text.size(), qPrintable(path));
}

inline QByteArray datasetCsv(int i, int frames, bool prediction, bool corrupt)
{
    const QStringList shapes = vocab::arkitAppleOrder();
    QByteArray text = shapes.join(QLatin1Char(',')).toUtf8() + '\n';
    for (int f = 0; f < frames; ++f) {
        QStringList cells;
        for (int c = 0; c < shapes.size(); ++c)
            cells << QString::number(datasetValue(i, f, c, prediction), 'g', 9);
        if (corrupt && f == 2)
            cells[5] = QStringLiteral("abc");
        text += cells.join(QLatin1Char(',')).toUtf8() + '\n';
    }
    return text;
}

inline GeneratedDataset writeDataset(const QString &root, int pairs, int corrupt, int frames = 12)
{
    GeneratedDataset d{root, QDir(root).filePath(QStringLiteral("gt")), QDir(root).filePath(QStringLiteral("pred")), {}, {}};
    QDir().mkpath(d.groundTruth);
    QDir().mkpath(d.predictions);
    for (int i = 0; i < pairs; ++i) {
        const QString key = datasetKey(i);
        d.keys << key;
        writeText(QDir(d.groundTruth).filePath(key + QStringLiteral(".csv")), datasetCsv(i, frames, false, false));
        const QString pred = QDir(d.predictions).filePath(QStringLiteral("_pred_") + key + QStringLiteral(".csv"));
        writeText(pred, datasetCsv(i, frames, true, i < corrupt));
        if (i < corrupt)
            d.corruptFiles << pred;
    }
    writeText(QDir(d.groundTruth).filePath(QStringLiteral("P9!high!Sunpaired.csv")), datasetCsv(0, frames, false, false));
    writeText(QDir(d.predictions).filePath(QStringLiteral("_pred_P9!low!Sorphan.csv")), datasetCsv(0, frames, true, false));
    d.keys.sort();
    return d;
}

}  // namespace aubs::test
