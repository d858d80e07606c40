#pragma once
// File formats the studio reads, their detection, and the one entry point that reads any track.

#include "core/io/read_options.h"
#include "core/model/track.h"

#include <QByteArray>
#include <QString>
#include <optional>

namespace aubs {

enum class Format {
    Unknown,
    OpenFace,          // OpenFace 2.x FeatureExtraction CSV
    LiveLinkFace,      // Epic Live Link Face CSV (ARKit capture), optional take.json beside it
    PlainBlendShapes,  // 52 named blend-shape columns, optional time column (the paper's files)
    EmoTalkNpy,        // NumPy .npy, N x 52, alphabetical ARKit order, 30 fps
    MediaPipeCsv,      // MediaPipe Face Landmarker blend shapes, one row per frame
    MediaPipeJson,     // MediaPipe Face Landmarker blend shapes, JSON per frame
    Audio2FaceJson,    // NVIDIA Audio2Face blend-shape export
    Video,             // anything OpenCV/FFmpeg decodes: mp4, mkv, avi, wmv, mov
    TimecodeTable,     // Filename,Timecode table of sync points (Live Link Face tc.csv): not a track
    LiveLinkCapture,   // raw capture of Live Link Face's UDP stream (core/live/raw_capture.h)
};

// Stable id used in JSON and --format: "openface", "livelinkface", "plain", "emotalk-npy",
// "mediapipe-csv", "mediapipe-json", "audio2face-json", "video", "timecode-table", "livelink-capture", "unknown".
QString formatId(Format f);
std::optional<Format> formatFromId(const QString &id);
bool isTrackFormat(Format f);  // everything but Video, TimecodeTable and Unknown

// Decides the format from the first bytes of the file (never from the extension alone: .csv is
// shared by five formats); the extension only decides among videos OpenCV may still open.
// Unknown when nothing fits (also when the file cannot be read).
Format detectFormat(const QString &path);
// The same from the first bytes of a file (64 KiB are plenty); path only for its extension.
Format detectFormatFromBytes(const QByteArray &head, const QString &path);

// Reads any track format (detected when format is Unknown). Throws FileError naming the file,
// line and column for bad input, and for a video, a timecode table or an unknown format.
// Live Link Face captures take their timecode rate from a take.json beside them.
Track readTrack(const QString &path, Format format = Format::Unknown, const ReadOptions &options = {});

// Parses a track from bytes already in memory (what readTrack does after reading the file, for
// fuzzing and for data that is not in a file); path only names the source in messages.
Track parseTrack(const QByteArray &bytes, const QString &path, Format format = Format::Unknown,
                 const ReadOptions &options = {});

}  // namespace aubs
