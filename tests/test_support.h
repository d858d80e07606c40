#pragma once
// Helpers shared by the test suites: where the test data is, and the ../shared folder that only
// developers and CI have.

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QTest>

namespace aubs::test {

inline QString dataPath(const QString &relative)
{
    return QDir(QStringLiteral(AUBS_TEST_DATA_DIR)).filePath(relative);
}

// Path inside ../shared, or empty when the folder is absent (the caller QSKIPs).
inline QString sharedPath(const QString &relative)
{
    const QDir shared(QStringLiteral(AUBS_SHARED_DIR));
    if (!shared.exists())
        return {};
    const QString p = shared.filePath(relative);
    return QFileInfo::exists(p) ? p : QString();
}

// The JSON object in a file, or an empty object when it cannot be read (the caller's checks fail).
inline QJsonObject readJsonObject(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

// CI sets CI=true: there every requirement of a test (data, OpenGL, a sound server, Slurm) must
// be met, so a missing one fails the test instead of skipping it.
inline bool inCi()
{
    return qEnvironmentVariable("CI") == QLatin1String("true");
}

}  // namespace aubs::test

// Skips the current test with a reason on a user's machine; in CI (CI=true) fails it instead.
#define AUBS_SKIP_UNLESS_CI(reason)                                                         \
    do {                                                                                    \
        if (aubs::test::inCi())                                                             \
            QFAIL(qPrintable(QStringLiteral("required in CI: ") + QString(reason)));               \
        QSKIP(qPrintable(QString(reason)));                                                 \
    } while (false)

// Skips the current test when ../shared (or the file inside it) is absent; fails in CI, which
// always has ../shared beside the clone.
#define AUBS_REQUIRE_SHARED(var, relative)                                                  \
    const QString var = aubs::test::sharedPath(QStringLiteral(relative));                   \
    if (var.isEmpty())                                                                      \
        AUBS_SKIP_UNLESS_CI(QStringLiteral("../shared is absent on this machine: " relative " not available"))
