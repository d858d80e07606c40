#pragma once
// The one way every writer in aubs puts bytes on disk (docs/hardening.md, "Writers").
//
// A regular file (or a path that does not exist yet) is written all-or-nothing: the bytes go to
// a temporary file in the same folder, are flushed to the disk (fsync), and only then renamed
// over the target, so a crash, a kill or a full disk leaves either the old file or the new one,
// never a fragment. A replaced file keeps its permission bits; a read-only one is refused unless
// the caller allows it. Anything that is not a regular file (a character device such as
// /dev/null or /dev/full, a FIFO) is written in place, because renaming over it would replace
// the device node with a plain file. A folder is refused. Every write, flush and close is
// checked; errors are FileErrors that name the path and the system's reason ("No space left on
// device").
//
// Writers that hand a path to a library (OpenCV's VideoWriter) use AtomicOutput: it gives them a
// temporary path with the target's extension, and commit() moves the finished file into place.

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace aubs {

struct WriteOptions {
    bool replaceReadOnly = false;  // replace a file that has no write permission (keeps its mode)
};

// The command line's --force: every writer of this process may then replace read-only files, as
// if each had passed replaceReadOnly (set once, before any output; the studio never sets it).
void allowReplacingReadOnlyFiles(bool allow);

// Writes bytes to path atomically (see above). Throws FileError.
void writeFileAtomically(const QString &path, const QByteArray &bytes, const WriteOptions &options = {});

// A file being written under a temporary name until commit(); removed if never committed.
class AtomicOutput {
public:
    explicit AtomicOutput(QString target, const WriteOptions &options = {});
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput &) = delete;
    AtomicOutput &operator=(const AtomicOutput &) = delete;

    // Where to write: a fresh temporary path beside the target (same extension), or the target
    // itself when it is a device or FIFO (written in place).
    const QString &writePath() const { return m_writePath; }
    const QString &target() const { return m_target; }
    bool inPlace() const { return m_inPlace; }
    // Flushes the written file to disk and renames it over the target. Throws FileError.
    void commit();

private:
    QString m_target;
    QString m_writePath;
    bool m_inPlace = false;
    bool m_committed = false;
    int m_mode = -1;  // permission bits of the file being replaced, -1 when there is none
};

// True when a and b name the same existing file (same device and inode: links and other
// spellings of one path included).
bool sameFile(const QString &a, const QString &b);

// Throws FileError naming output when it is one of inputs (by path, link or inode), or when an
// input is a folder and output is an existing file inside it (at any depth), before anything is
// read or written: an output must never destroy an input. A new file inside an input folder is
// allowed (it replaces nothing). An empty output (an option not given) is no output.
void refuseOutputOntoInputs(const QString &output, const QStringList &inputs);

// For an output folder whose files are named later: throws FileError when the folder is one of
// the input folders, lies inside one, or holds one (its files could replace inputs).
void refuseOutputFolderOntoInputs(const QString &folder, const QStringList &inputs);

// The system's message for errno e ("No space left on device"), never "Unknown error".
QString systemErrorText(int e);

}  // namespace aubs
