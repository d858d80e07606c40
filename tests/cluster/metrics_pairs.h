#pragma once
// Generated recordings for the batch-command tests of tests/cluster: ground truth as the paper's
// 52-column CSVs in DIR/gt/<key>.csv and a prediction near each in DIR/pred/_pred_<key>.csv, keyed
// participant!volume!script like the paper's data set.

#include "core/model/vocabulary.h"

#include <QDir>
#include <QFile>
#include <QStringList>
#include <QTest>

#include <algorithm>
#include <random>

namespace aubs::test {

inline void writeMetricsPairs(const QString &dir, int count, unsigned seed = 7)
{
    QVERIFY(QDir(dir).mkpath(QStringLiteral("gt")) && QDir(dir).mkpath(QStringLiteral("pred")));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> weight(0, 1), noise(-0.1, 0.1);
    QStringList header;
    for (const QString &n : aubs::vocab::arkitLiveLinkOrder())
        header << aubs::vocab::liveLinkName(n);
    const QStringList volumes{QStringLiteral("high"), QStringLiteral("low"), QStringLiteral("normal"),
                              QStringLiteral("muffled")};
    for (int i = 0; i < count; ++i) {
        const QString key = QStringLiteral("P%1!%2!vowel_%3").arg(i % 3).arg(volumes[i % 4]).arg(i);
        QByteArray gt = header.join(QLatin1Char(',')).toUtf8() + "\n", pred = gt;
        for (int frame = 0; frame < 60 + 7 * i; ++frame) {
            QStringList g, p;
            for (int c = 0; c < 52; ++c) {
                const double v = weight(rng);
                g << QString::number(v, 'g', 8);
                p << QString::number(std::clamp(v + noise(rng), 0.0, 1.0), 'g', 8);
            }
            gt += g.join(QLatin1Char(',')).toUtf8() + "\n";
            pred += p.join(QLatin1Char(',')).toUtf8() + "\n";
        }
        const QString gtPath = dir + QStringLiteral("/gt/") + key + QStringLiteral(".csv");
        const QString predPath = dir + QStringLiteral("/pred/_pred_") + key + QStringLiteral(".csv");
        for (const auto &[path, bytes] : {std::pair{gtPath, gt}, std::pair{predPath, pred}}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QCOMPARE(f.write(bytes), bytes.size());
        }
    }
}

}  // namespace aubs::test
