#pragma once
// Records one phone's samples as a take folder in the Live Link Face app's own layout
// (docs/live.md, "Take folders"): <slate>_<take>_<subject>.csv (the app's CSV), frame_log.csv
// (a B line per row: the host clock of its arrival, ns) and take.json. So the take reads in this
// studio and in tools that read the app's takes, and its rows carry the host clock the webcam
// and microphone are stamped with.
//
// A take grows while it is recorded, so it is the one output not written atomically: each row
// is written straight to the files (unbuffered) as it comes, so a killed studio loses nothing
// that arrived; take.json says "aubsRecording": true until finish() rewrites it (atomically)
// with the frame count and the start and end times. recoverTake() completes a take left
// unfinished. A write that fails (a full disk) throws; what was written before stays readable.

#include "core/live/livelink_receiver.h"

#include <QFile>
#include <QString>
#include <memory>

namespace aubs::live {

struct TakeInfo {
    QString slate = QStringLiteral("aubs");
    int take = 1;
    QString subject;   // the phone's name
    QString deviceId;
};

class TakeWriter {
public:
    // Creates dir (refused when it holds files already) and the CSV with its header. Throws
    // FileError.
    TakeWriter(const QString &dir, TakeInfo info);
    ~TakeWriter();
    TakeWriter(const TakeWriter &) = delete;
    TakeWriter &operator=(const TakeWriter &) = delete;

    // One row of the CSV and one line of the frame log, written through. Throws FileError
    // (nothing more is written after a failure).
    void append(const Sample &sample);
    // take.json completed, atomically (after a failed append, as recoverTake() completes it).
    // Throws FileError; the take then stays unfinished, for recoverTake() on the next start.
    void finish();

    const QString &dir() const { return m_dir; }
    QString csvPath() const;
    qint64 rows() const { return m_rows; }

private:
    void writeTakeJson(bool recording);

    QString m_dir;
    TakeInfo m_info;
    QFile m_csv, m_log;
    qint64 m_rows = 0;
    qint64 m_firstNs = 0, m_lastNs = 0;
    QString m_firstTimecode, m_lastTimecode;
    int m_rate = 0;
    bool m_failed = false, m_finished = false;
};

// text as a file name part: anything but ASCII letters, digits, '_' and '-' becomes '_'.
QString fileNamePart(const QString &text);

// The CSV a take folder of ours holds (the one named in take.json), for the reader.
QString takeCsvPath(const QString &dir);

// True when dir holds a take whose recording was not finished (take.json says so).
bool takeInProgress(const QString &dir);

// Completes a take left unfinished: cuts a partial last line from the CSV and the frame log,
// keeps the rows both hold, and writes take.json as finish() would. Returns what it did, one
// line each. Throws FileError when the folder is not a take of ours.
QStringList recoverTake(const QString &dir);

// recoverTake() on every unfinished take in root's folders and their subfolders (a take's
// folder and its phones' folders): what the studio does on start for its takes folder. Returns
// one line per take recovered or not recoverable (with the reason).
QStringList recoverUnfinishedTakes(const QString &root);

}  // namespace aubs::live
