#include "core/live/take_project.h"

#include "core/io/file_error.h"
#include "core/live/take_writer.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>

namespace aubs::live {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::live)
};

// The host clock (ns) in a given field of the first data line of a CSV, skipping header lines.
qint64 firstStamp(const QString &path, int headerLines, int field)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw FileError(path, Text::tr("cannot open: %1").arg(f.errorString()));
    for (int i = 0; i < headerLines; ++i)
        f.readLine(4096);
    const QList<QByteArray> fields = f.readLine(4096).trimmed().split(',');
    bool ok = false;
    const qint64 ns = fields.size() > field ? fields[field].toLongLong(&ok) : 0;
    if (!ok)
        throw FileError(path, Text::tr("no host clock time in its first line"), headerLines + 1, field + 1);
    return ns;
}

}  // namespace

Project takeProject(const QStringList &subjectDirs, const QString &video, const QString &videoStamps)
{
    if (subjectDirs.isEmpty())
        throw FileError(QString(), Text::tr("a take without any phone's rows has no project"));
    Project p;
    for (const QString &dir : subjectDirs) {
        RecordingTrack t = readRecordingTrack(takeCsvPath(dir));
        t.name = QFileInfo(dir).fileName();
        t.role = TrackRole::GroundTruth;
        p.recording.tracks.push_back(std::move(t));
    }
    if (!video.isEmpty()) {
        RecordingTrack v = readRecordingTrack(video);
        v.name = Text::tr("camera");
        const qint64 rows0 = firstStamp(QDir(subjectDirs.first()).filePath(QStringLiteral("frame_log.csv")), 0, 2);
        v.offsetSeconds = double(firstStamp(videoStamps, 1, 1) - rows0) / 1e9;
        p.recording.tracks.push_back(std::move(v));
    }
    return p;
}

Project writeTakeProject(const QString &takeDir, const QStringList &subjectDirs, const QString &video, const QString &videoStamps,
                         QString *path)
{
    const QString file = QDir(takeDir).filePath(QStringLiteral("take.aubs"));
    Project p = takeProject(subjectDirs, video, videoStamps);
    saveProject(p, file);
    if (path)
        *path = file;
    return p;
}

}  // namespace aubs::live
