#pragma once
// A project (.aubs file, JSON) is one recording with everything needed to reopen it as it was:
// the tracks' files (paths relative to the project file), roles, names, offsets and rates, the
// view settings of the panels and the annotations. The data itself stays in the tracks' files.
//
// Schema (version 1):
//   { "format": "aubs-project", "version": 1,
//     "key": "<recording key>",
//     "tracks": [ { "name", "role", "path" (relative to the project file, '/' separators),
//                   "format" (format id), "offset_seconds", "rate_hz", "produced_by" } ],
//     "view": { <panel key>: {...} }, "annotations": {...} }
// Keys this version does not know (at the top level and in each track) are kept and written back
// unchanged, so a project saved by a newer studio (or with annotations from a newer feature)
// survives a round trip through an older one.
//
// A track whose file is missing is not dropped: it is loaded as a placeholder (isMissing) that keeps
// its entry, so saving the project again never loses it, and the studio offers to locate the file.

#include "core/model/recording.h"

#include <QJsonObject>
#include <QString>
#include <vector>

namespace aubs {

inline constexpr int kProjectSchemaVersion = 1;
inline constexpr const char *kProjectExtension = ".aubs";

struct Project {
    Recording recording;
    QJsonObject view;         // each panel stores its settings under its own key
    QJsonObject annotations;  // owned by the annotation feature, preserved verbatim
    QJsonObject unknownKeys;  // top-level keys of a newer schema, written back unchanged
    // Unknown keys per track entry, parallel to recording.tracks (may be shorter: none).
    std::vector<QJsonObject> unknownTrackKeys;
};

// A track that could not be read when the project was opened.
struct MissingFile {
    int trackIndex = -1;
    QString path;    // absolute path the project pointed to
    QString reason;  // the reader's message (FileError::toString) or "file not found"
};

struct LoadedProject {
    Project project;
    std::vector<MissingFile> missing;
};

// Serialises to JSON; paths are written relative to projectDir.
QJsonObject projectToJson(const Project &project, const QString &projectDir);
// Reads a project's JSON and its tracks' files. Throws FileError for a file that is not a project
// (or of a newer major version); an unreadable track file becomes a MissingFile, never an error.
LoadedProject projectFromJson(const QJsonObject &json, const QString &projectDir, const QString &fileForErrors);

// Atomic save (writeFileAtomically: the old file stays intact until the new one is complete).
// Throws FileError, also for a path that is one of the project's own files (project_sources.h).
void saveProject(const Project &project, const QString &path);
// Throws FileError naming the file (and the JSON offset of a syntax error).
LoadedProject loadProject(const QString &path);

// Reads one file (track or video) as a RecordingTrack with a default name and role guessed from
// its format (Live Link Face: ground truth, OpenFace: AU input, video: video). Throws FileError.
RecordingTrack readRecordingTrack(const QString &path);

// A placeholder for a track whose file is missing; keeps path, format and rate for saving.
RecordingTrack missingTrack(const QString &path, const QString &formatId, TrackRole role, double rateHz);
bool isMissing(const RecordingTrack &track);
// The file a track was read from (its data's source path, or the video's path).
QString trackPath(const RecordingTrack &track);

// A copy of track re-timed to a regular rate: sample i at startTime() + i / hz.
Track retimed(const Track &track, double hz);

}  // namespace aubs
