#include "core/project/recovery.h"

#include "core/io/file_bytes.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/project/project_limits.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QUuid>
#include <algorithm>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::RecoveryStore)
};

QString lockPathOf(const QString &recoveryFile)
{
    const QFileInfo info(recoveryFile);
    return info.dir().filePath(info.completeBaseName() + QStringLiteral(".lock"));
}

QJsonObject readJson(const QString &path)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(readFileBytes(path, kMaxProjectBytes), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        throw FileError(path, Text::tr("not a readable recovery file (%1)").arg(error.errorString()));
    return doc.object();
}

}  // namespace

RecoveryStore::RecoveryStore(const QString &folder) : m_folder(QDir::cleanPath(folder))
{
    if (!QDir().mkpath(m_folder))
        throw FileError(m_folder, Text::tr("cannot create the recovery folder"));
    const QString id = QUuid::createUuid().toString(QUuid::WithoutBraces);
    m_file = QDir(m_folder).filePath(QStringLiteral("session-%1%2").arg(id, QLatin1String(kProjectExtension)));
    m_lock = std::make_unique<QLockFile>(lockPathOf(m_file));
    m_lock->setStaleLockTime(0);  // only a dead owner makes a lock stale, never its age
    if (!m_lock->tryLock(0))
        throw FileError(m_lock->fileName(), Text::tr("cannot take the recovery lock"));
}

RecoveryStore::~RecoveryStore() = default;

void RecoveryStore::write(const Project &project, const QString &originalProject)
{
    QJsonObject json = projectToJson(project, m_folder);
    json.insert("recovery", QJsonObject{{"original", originalProject},
                                        {"saved_at", QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)}});
    writeFileAtomically(m_file, QJsonDocument(json).toJson(QJsonDocument::Compact));
}

void RecoveryStore::discard()
{
    QFile::remove(m_file);
}

std::vector<RecoveryEntry> RecoveryStore::pending() const
{
    std::vector<RecoveryEntry> out;
    const QDir dir(m_folder);
    const QString pattern = QStringLiteral("session-*") + QLatin1String(kProjectExtension);
    for (const QFileInfo &info : dir.entryInfoList({pattern}, QDir::Files)) {
        if (info.absoluteFilePath() == QFileInfo(m_file).absoluteFilePath())
            continue;
        QLockFile lock(lockPathOf(info.absoluteFilePath()));
        lock.setStaleLockTime(0);
        if (!lock.tryLock(0))
            continue;  // its studio is still running
        lock.unlock();
        try {
            const QJsonObject json = readJson(info.absoluteFilePath());
            const QJsonObject rec = json.value("recovery").toObject();
            RecoveryEntry e;
            e.file = info.absoluteFilePath();
            e.originalProject = rec.value("original").toString();
            e.savedAt = QDateTime::fromString(rec.value("saved_at").toString(), Qt::ISODateWithMs);
            e.trackCount = int(json.value("tracks").toArray().size());
            out.push_back(e);
        } catch (const FileError &) {
            // Not written by this studio (its writer never leaves a partial file): not offered.
        }
    }
    std::sort(out.begin(), out.end(), [](const auto &a, const auto &b) { return a.savedAt > b.savedAt; });
    return out;
}

LoadedProject RecoveryStore::restore(const RecoveryEntry &entry) const
{
    QJsonObject json = readJson(entry.file);
    json.remove("recovery");
    return projectFromJson(json, m_folder, entry.file);
}

void RecoveryStore::remove(const RecoveryEntry &entry) const
{
    QFile::remove(entry.file);
    QFile::remove(lockPathOf(entry.file));
}

}  // namespace aubs
