#pragma once
// What the training tests share: the paper-shaped keys of a data set, writing a small file.

#include "core/infer/gru_network.h"
#include "core/train/gru_trainer.h"
#include "core/model/vocabulary.h"

#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <algorithm>
#include <cmath>
#include <QString>
#include <QStringList>
#include <QTest>

namespace aubs::test {

// 9 participants x 4 volumes x 105 scripts (EMOTION100_001..100, vowel_0..4) = 3,780 keys of the
// paper's shape; dropOutliers removes 30 of them (every 126th), leaving the paper's 3,750.
inline QStringList paperShapedKeys(bool dropOutliers)
{
    QStringList keys;
    const char *volumes[] = {"high", "low", "normal", "muffled"};
    for (int p = 0; p < 9; ++p) {
        const QString participant = QStringLiteral("%1-1998-5c3c-892f-5cef247522d6").arg(p * 0x1234567 + 0x082b6e2e, 8, 16, QLatin1Char('0'));
        for (const char *v : volumes) {
            for (int s = 1; s <= 100; ++s)
                keys << participant + QLatin1Char('!') + QLatin1String(v) + QStringLiteral("!EMOTION100_%1").arg(s, 3, 10, QLatin1Char('0'));
            for (int s = 0; s < 5; ++s)
                keys << participant + QLatin1Char('!') + QLatin1String(v) + QStringLiteral("!vowel_%1").arg(s);
        }
    }
    if (dropOutliers)
        for (int i = 29; i >= 0; --i)
            keys.removeAt(i * 126);
    return keys;
}

inline void writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY2(f.open(QIODevice::WriteOnly), qPrintable(path));
    QCOMPARE(f.write(bytes), bytes.size());
}

// A corrected pair as `aubs lag --export-aligned` lays it out: DIR/au/<key>.csv (the 17 AU
// columns) and DIR/ground_truth/<key>.csv (the 52 PascalCase columns), one row per frame.
inline void writePairFiles(const QDir &dir, const QString &key, const infer::FrameMatrix &input, const infer::FrameMatrix &target)
{
    QVERIFY(dir.mkpath(QStringLiteral("au")) && dir.mkpath(QStringLiteral("ground_truth")));
    QStringList shapes;
    for (const QString &s : vocab::arkitLiveLinkOrder())
        shapes << s.at(0).toUpper() + s.mid(1);
    auto text = [](const QStringList &header, const infer::FrameMatrix &m) {
        QByteArray out = header.join(QLatin1Char(',')).toUtf8() + '\n';
        for (Eigen::Index t = 0; t < m.cols(); ++t) {
            for (Eigen::Index r = 0; r < m.rows(); ++r) {
                if (r)
                    out += ',';
                out += QByteArray::number(double(m(r, t)), 'g', 9);
            }
            out += '\n';
        }
        return out;
    };
    writeFile(dir.filePath(QStringLiteral("au/") + key + QStringLiteral(".csv")), text(vocab::openFaceIntensityAus(), input));
    writeFile(dir.filePath(QStringLiteral("ground_truth/") + key + QStringLiteral(".csv")), text(shapes, target));
}

// 50 recordings (5 participants x 2 volumes x 5 scripts) of 80-160 frames: smooth AU-like
// signals in [0, 1], and the teacher's outputs for them.
inline void writeTeacherData(const QDir &dir)
{
    infer::GruWeights teacher = train::initialWeights(17, 12, 52, 0.3, 7);
    teacher.linearBias.array() += 0.1f;  // most shapes active, as real blend shapes are
    const infer::GruNetwork network(QStringLiteral("GRUNetPack"), teacher, true);
    QRandomGenerator rng(11);
    for (int p = 0; p < 5; ++p)
        for (const char *volume : {"high", "low"})
            for (int s = 0; s < 5; ++s) {
                const int frames = 80 + int(rng.bounded(81));
                infer::FrameMatrix input(17, frames);
                for (int c = 0; c < 17; ++c) {
                    const double f = 0.01 + 0.05 * rng.generateDouble(), phase = 6.283 * rng.generateDouble();
                    const double amplitude = 0.5 * rng.generateDouble();
                    for (int t = 0; t < frames; ++t)
                        input(c, t) = float(std::clamp(0.3 + amplitude * std::sin(6.283 * f * t + phase), 0.0, 1.0));
                }
                const QString key = QStringLiteral("p%1!%2!vowel_%3").arg(p).arg(QLatin1String(volume)).arg(s);
                test::writePairFiles(dir, key, input, network.predictOne(input));
            }
}

}  // namespace aubs::test
