#include "core/project/project.h"
#include "core/project/project_sources.h"

#include "core/io/file_bytes.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/project/project_limits.h"
#include "core/io/format.h"
#include "core/io/video_probe.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::Project)
};

// The keys this version writes; everything else in an entry is kept as unknown.
const QStringList &knownTopKeys()
{
    static const QStringList keys{"format", "version", "key", "tracks", "view", "annotations"};
    return keys;
}

const QStringList &knownTrackKeys()
{
    static const QStringList keys{"name", "role", "path", "format", "offset_seconds", "rate_hz", "produced_by"};
    return keys;
}

QJsonObject withoutKeys(const QJsonObject &o, const QStringList &known)
{
    QJsonObject rest;
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key()))
            rest.insert(it.key(), it.value());
    return rest;
}

double trackRate(const RecordingTrack &t)
{
    if (t.track)
        return t.track->nominalRate();
    return t.video ? t.video->fps : 0.0;
}

QString trackFormatId(const RecordingTrack &t)
{
    if (t.video)
        return formatId(Format::Video);
    return t.track ? t.track->source().format : QString();
}

TrackRole defaultRole(Format f)
{
    switch (f) {
    case Format::OpenFace: return TrackRole::AuInput;
    case Format::LiveLinkFace: return TrackRole::GroundTruth;
    case Format::Video: return TrackRole::Video;
    default: return TrackRole::Prediction;
    }
}

}  // namespace

QString trackPath(const RecordingTrack &t)
{
    if (t.video)
        return t.video->path;
    return t.track ? t.track->source().path : QString();
}

bool isMissing(const RecordingTrack &t)
{
    if (t.video)
        return t.video->frameCount <= 0;
    return !t.track || t.track->isEmpty();
}

RecordingTrack missingTrack(const QString &path, const QString &formatIdText, TrackRole role, double rateHz)
{
    RecordingTrack rt;
    rt.role = role;
    rt.name = QFileInfo(path).completeBaseName();
    if (formatIdText == formatId(Format::Video)) {
        VideoInfo v;
        v.path = path;
        v.fps = rateHz;
        rt.video = v;
        return rt;
    }
    auto placeholder = std::make_shared<Track>();
    placeholder->setNominalRate(rateHz);
    placeholder->setSource({path, formatIdText, Text::tr("missing file"), {}});
    rt.track = std::move(placeholder);
    return rt;
}

Track retimed(const Track &track, double hz)
{
    Track out(track.channelNames(), track.values(),
              regularTimestamps(track.sampleCount(), hz, track.startTime()), hz, track.kind());
    for (int i = 0; i < track.sampleCount(); ++i)
        out.setValid(i, track.isValid(i));
    SourceInfo source = track.source();
    source.notes += (source.notes.isEmpty() ? QString() : QStringLiteral("; "))
                    + Text::tr("re-timed to %1 Hz").arg(hz);
    out.setSource(source);
    return out;
}

RecordingTrack readRecordingTrack(const QString &path)
{
    const Format f = detectFormat(path);
    RecordingTrack rt;
    rt.name = QFileInfo(path).completeBaseName();
    rt.role = defaultRole(f);
    if (f == Format::Video) {
        rt.video = probeVideo(path);
        return rt;
    }
    if (f == Format::Unknown)
        throw FileError(path, Text::tr("not a format the studio reads (OpenFace or Live Link Face CSV, "
                                 "blend-shape CSV, .npy, MediaPipe, Audio2Face JSON or a video)"));
    auto track = std::make_shared<Track>(readTrack(path, f));
    if (track->source().path.isEmpty() || track->source().format.isEmpty()) {
        SourceInfo s = track->source();
        s.path = path;
        s.format = formatId(f);
        track->setSource(s);
    }
    rt.track = std::move(track);
    return rt;
}

QJsonObject projectToJson(const Project &project, const QString &projectDir)
{
    const QDir dir(projectDir);
    QJsonObject root = project.unknownKeys;
    root.insert("format", "aubs-project");
    root.insert("version", kProjectSchemaVersion);
    root.insert("key", project.recording.key.text);
    QJsonArray tracks;
    for (size_t i = 0; i < project.recording.tracks.size(); ++i) {
        const RecordingTrack &t = project.recording.tracks[i];
        QJsonObject e = i < project.unknownTrackKeys.size() ? project.unknownTrackKeys[i] : QJsonObject();
        e.insert("name", t.name);
        e.insert("role", roleName(t.role));
        e.insert("path", QDir::fromNativeSeparators(dir.relativeFilePath(trackPath(t))));
        e.insert("format", trackFormatId(t));
        e.insert("offset_seconds", t.offsetSeconds);
        e.insert("rate_hz", trackRate(t));
        if (!t.producedBy.isEmpty())
            e.insert("produced_by", t.producedBy);
        tracks.append(e);
    }
    root.insert("tracks", tracks);
    root.insert("view", project.view);
    root.insert("annotations", project.annotations);
    return root;
}

LoadedProject projectFromJson(const QJsonObject &root, const QString &projectDir, const QString &file)
{
    if (root.value("format").toString() != QLatin1String("aubs-project"))
        throw FileError(file, Text::tr("not an aubs project: expected \"format\": \"aubs-project\""));
    const int version = root.value("version").toInt(0);
    if (version < 1 || version > kProjectSchemaVersion)
        throw FileError(file, Text::tr("project schema version %1 is not supported (this studio reads 1 to %2)")
                                  .arg(version).arg(kProjectSchemaVersion));
    if (!root.value("tracks").isArray())
        throw FileError(file, Text::tr("\"tracks\" must be an array"));

    LoadedProject out;
    Project &p = out.project;
    p.recording.key.text = root.value("key").toString();
    p.view = root.value("view").toObject();
    p.annotations = root.value("annotations").toObject();
    p.unknownKeys = withoutKeys(root, knownTopKeys());

    const QDir dir(projectDir);
    const QJsonArray tracks = root.value("tracks").toArray();
    for (int i = 0; i < tracks.size(); ++i) {
        if (!tracks[i].isObject())
            throw FileError(file, Text::tr("track %1: expected an object").arg(i + 1));
        const QJsonObject e = tracks[i].toObject();
        const QString relative = e.value("path").toString();
        if (relative.isEmpty())
            throw FileError(file, Text::tr("track %1: \"path\" is missing").arg(i + 1));
        const QString path = QDir::cleanPath(dir.absoluteFilePath(relative));
        const auto role = roleFromName(e.value("role").toString()).value_or(TrackRole::Other);
        const double rate = e.value("rate_hz").toDouble(0.0);
        const QString format = e.value("format").toString();

        RecordingTrack rt;
        try {
            if (!QFileInfo::exists(path))
                throw FileError(path, Text::tr("file not found"));
            rt = readRecordingTrack(path);
            // The saved rate differs from the file's only when the user re-timed the track.
            if (rt.track && rate > 0 && std::abs(rt.track->nominalRate() - rate) > 1e-9)
                rt.track = std::make_shared<const Track>(retimed(*rt.track, rate));
        } catch (const FileError &error) {
            rt = missingTrack(path, format, role, rate);
            out.missing.push_back({i, path, error.toString()});
        }
        rt.name = e.value("name").toString(rt.name);
        rt.role = role;
        rt.offsetSeconds = e.value("offset_seconds").toDouble(0.0);
        rt.producedBy = e.value("produced_by").toString();
        p.recording.tracks.push_back(std::move(rt));
        p.unknownTrackKeys.push_back(withoutKeys(e, knownTrackKeys()));
    }
    if (p.recording.key.text.isEmpty() && !p.recording.tracks.empty()) {
        if (auto key = KeyPattern::paper().match(trackPath(p.recording.tracks.front())))
            p.recording.key = *key;
    }
    return out;
}

QStringList projectSourceFiles(const Project &project)
{
    QStringList files;
    for (const RecordingTrack &t : project.recording.tracks)
        files << trackPath(t);
    return files;
}

void saveProject(const Project &project, const QString &path)
{
    refuseOutputOntoInputs(path, projectSourceFiles(project));  // a save never replaces a capture or video
    const QFileInfo info(path);
    const QByteArray bytes =
        QJsonDocument(projectToJson(project, info.absolutePath())).toJson(QJsonDocument::Indented);
    writeFileAtomically(path, bytes);
}

LoadedProject loadProject(const QString &path)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(readFileBytes(path, kMaxProjectBytes), &error);
    if (error.error != QJsonParseError::NoError)
        throw FileError(path, Text::tr("invalid JSON at byte %1: %2").arg(error.offset).arg(error.errorString()));
    if (!doc.isObject())
        throw FileError(path, Text::tr("not an aubs project: expected a JSON object"));
    return projectFromJson(doc.object(), QFileInfo(path).absolutePath(), path);
}

}  // namespace aubs
