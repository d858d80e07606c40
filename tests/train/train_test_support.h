#pragma once
// What the training tests share: the paper-shaped keys of a data set, writing a small file.

#include <QFile>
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

}  // namespace aubs::test
