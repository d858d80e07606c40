#pragma once
// Epic Live Link Face CSV (see docs/io.md, "Live Link Face" and timecode.h for what the
// timecode's parts mean).

#include "core/io/read_options.h"
#include "core/model/track.h"

#include <QByteArray>
#include <QStringList>
#include <optional>
#include <vector>

namespace aubs {

// What take.json beside a capture says. The app (1.3.2, 1.4.2) writes the timecode rate as
// "videoTargetFrameRate" and no "fps"; any field may be missing in other versions.
struct LiveLinkTake {
    double fps = 0.0;   // the timecode rate; 0 when absent or not a positive number
    int frames = 0;     // 0 when absent
    QString path;       // of take.json, for notes
};

// Reads the take.json in the folder of csvPath; nullopt when there is none. Throws FileError
// when it exists but cannot be read or is not a JSON object (callers reading a capture turn
// that into a note: a sidecar never makes a readable CSV unreadable).
std::optional<LiveLinkTake> readLiveLinkTake(const QString &csvPath);

// The host clock of every blend-shape row, from the `B` lines of the take's frame_log.csv
// (`B,index,value,timescale,timecode,flag`; docs/live.md): exact where the timecode is rounded.
struct LiveLinkFrameLog {
    std::vector<qint64> value;  // of each B line, in timescale units, index order
    qint64 timescale = 0;       // units per second (1e9: nanoseconds)
    QString path;
};

// Reads the frame_log.csv in the folder of csvPath; nullopt when there is none. Throws FileError
// (file and line) when it exists and is malformed: B indices not 0, 1, 2 ..., a timescale that
// is not positive or changes, a time going back.
std::optional<LiveLinkFrameLog> readLiveLinkFrameLog(const QString &csvPath);

// The sidecars of a capture as the reader uses them: each one that cannot be used is left out
// and the reason is in notes.
struct LiveLinkSidecars {
    std::optional<LiveLinkTake> take;
    std::optional<LiveLinkFrameLog> frameLog;
    QStringList notes;
};
LiveLinkSidecars readLiveLinkSidecars(const QString &csvPath);

// True for a header with a Timecode column and a BlendShapeCount (any case) column.
bool looksLikeLiveLinkFaceHeader(const QStringList &header);

// Parses the bytes of a Live Link Face CSV. The take gives the timecode rate (without it, or
// when the frame numbers contradict it, the rate is inferred from them and the notes say so);
// a frame log with one B line per row gives the rows' times (else it is ignored with a note).
Track parseLiveLinkFace(const QByteArray &bytes, const QString &path, const ReadOptions &options = {},
                        const LiveLinkSidecars &sidecars = {});

}  // namespace aubs
