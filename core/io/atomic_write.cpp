#include "core/io/atomic_write.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::AtomicWrite)
};

QByteArray native(const QString &path) { return QFile::encodeName(path); }

// Writes all of bytes to fd, retrying short writes and EINTR. Returns 0 or the errno.
int writeAll(int fd, const char *data, qint64 size)
{
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size_t(std::min<qint64>(size, qint64(1) << 30)));
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return errno;
        }
        data += n;
        size -= n;
    }
    return 0;
}

// A symbolic link is followed, so that the file it names is replaced, not the link.
QString resolvedTarget(const QString &path)
{
    const QFileInfo info(path);
    if (info.isSymLink()) {
        const QString target = info.symLinkTarget();
        if (!target.isEmpty())
            return target;
    }
    return path;
}

std::atomic<bool> replaceReadOnlyInProcess{false};

mode_t currentUmask()
{
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mask;
}

}  // namespace

void allowReplacingReadOnlyFiles(bool allow)
{
    replaceReadOnlyInProcess.store(allow);
}

QString systemErrorText(int e)
{
    if (e == 0)
        return Text::tr("unknown error");
    return QString::fromLocal8Bit(std::strerror(e));
}

AtomicOutput::AtomicOutput(QString target, const WriteOptions &options) : m_target(std::move(target))
{
    const QString resolved = resolvedTarget(m_target);
    struct stat st {};
    if (::stat(native(resolved).constData(), &st) == 0) {
        if (S_ISDIR(st.st_mode))
            throw FileError(m_target, Text::tr("is a folder, not a file"));
        if (!S_ISREG(st.st_mode)) {
            // A device or FIFO: renaming over it would replace the node, so write through it.
            m_inPlace = true;
            m_writePath = resolved;
            return;
        }
        if ((st.st_mode & 0222) == 0 && !options.replaceReadOnly && !replaceReadOnlyInProcess.load())
            throw FileError(m_target, Text::tr("is read-only (mode %1): not replaced")
                                          .arg(QString::number(st.st_mode & 07777, 8).rightJustified(4, QLatin1Char('0'))));
        m_mode = int(st.st_mode & 07777);
    }
    const QFileInfo info(resolved);
    const QString suffix = info.suffix().isEmpty() ? QString() : QStringLiteral(".") + info.suffix();
    QByteArray templ = native(info.absolutePath() + QStringLiteral("/.") + info.completeBaseName() +
                              QStringLiteral(".aubs-XXXXXX") + suffix);
    const int fd = ::mkstemps(templ.data(), int(native(suffix).size()));
    if (fd < 0)
        throw FileError(m_target, Text::tr("cannot write: %1").arg(systemErrorText(errno)));
    // mkstemps makes the file 0600; a new output gets the permissions any new file would get.
    const mode_t mode = m_mode >= 0 ? mode_t(m_mode) : (0666 & ~currentUmask());
    const bool chmodOk = ::fchmod(fd, mode) == 0;
    const int chmodErr = errno;
    ::close(fd);
    m_writePath = QFile::decodeName(templ);
    if (!chmodOk) {
        ::unlink(templ.constData());
        throw FileError(m_target, Text::tr("cannot write: %1").arg(systemErrorText(chmodErr)));
    }
    m_target = resolved;
}

AtomicOutput::~AtomicOutput()
{
    if (!m_committed && !m_inPlace && !m_writePath.isEmpty())
        ::unlink(native(m_writePath).constData());
}

void AtomicOutput::commit()
{
    if (m_committed)
        return;
    if (m_inPlace) {
        m_committed = true;
        return;
    }
    // The writer closed its file; make its bytes durable before they replace the old ones.
    const int fd = ::open(native(m_writePath).constData(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw FileError(m_target, Text::tr("cannot write: %1").arg(systemErrorText(errno)));
    const bool synced = ::fsync(fd) == 0;
    const int syncErr = errno;
    ::close(fd);
    if (!synced)
        throw FileError(m_target, Text::tr("cannot write: %1").arg(systemErrorText(syncErr)));
    if (::rename(native(m_writePath).constData(), native(m_target).constData()) != 0)
        throw FileError(m_target, Text::tr("cannot write: %1").arg(systemErrorText(errno)));
    m_committed = true;
    // The rename itself is durable once the folder is flushed; a failure here loses nothing.
    const int dir = ::open(native(QFileInfo(m_target).absolutePath()).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

void writeFileAtomically(const QString &path, const QByteArray &bytes, const WriteOptions &options)
{
    AtomicOutput out(path, options);
    const int flags = O_WRONLY | O_CLOEXEC | (out.inPlace() ? O_TRUNC : 0);
    const int fd = ::open(native(out.writePath()).constData(), flags);
    if (fd < 0)
        throw FileError(path, Text::tr("cannot write: %1").arg(systemErrorText(errno)));
    int err = writeAll(fd, bytes.constData(), bytes.size());
    if (::close(fd) != 0 && err == 0)
        err = errno;
    if (err != 0)
        throw FileError(path, Text::tr("cannot write: %1").arg(systemErrorText(err)));
    out.commit();
}

bool sameFile(const QString &a, const QString &b)
{
    struct stat sa {}, sb {};
    if (::stat(native(a).constData(), &sa) != 0 || ::stat(native(b).constData(), &sb) != 0)
        return false;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

namespace {

// The canonical form of a path that may not exist yet: its nearest existing ancestor resolved
// (links included), the rest appended.
QString canonicalOrPlanned(const QString &path)
{
    QFileInfo info(QFileInfo(path).absoluteFilePath());
    QStringList rest;
    while (!info.exists() && !info.fileName().isEmpty()) {
        rest.prepend(info.fileName());
        info = QFileInfo(info.absolutePath());
    }
    const QString base = info.canonicalFilePath();
    if (base.isEmpty())
        return {};
    return rest.isEmpty() ? base : QDir::cleanPath(base + QLatin1Char('/') + rest.join(QLatin1Char('/')));
}

// Whether path lies inside folder (canonical paths: links resolved), at any depth.
bool isInside(const QString &path, const QString &folder)
{
    const QString p = canonicalOrPlanned(path), f = QFileInfo(folder).canonicalFilePath();
    return !p.isEmpty() && !f.isEmpty() && p.startsWith(f == QLatin1String("/") ? f : f + QLatin1Char('/'));
}

}  // namespace

void refuseOutputOntoInputs(const QString &output, const QStringList &inputs)
{
    if (output.isEmpty())
        return;
    const QString outAbs = QFileInfo(output).absoluteFilePath();
    for (const QString &input : inputs) {
        if (input.isEmpty())
            continue;
        if (sameFile(output, input) || QFileInfo(input).absoluteFilePath() == outAbs)
            throw FileError(output, Text::tr("is also an input (%1): an output never replaces an input").arg(input));
        if (QFileInfo(input).isDir() && QFileInfo::exists(output) && isInside(output, input))
            throw FileError(output, Text::tr("is a file inside the input folder %1: an output never replaces an input").arg(input));
    }
}

void refuseOutputFolderOntoInputs(const QString &folder, const QStringList &inputs)
{
    for (const QString &input : inputs) {
        if (input.isEmpty() || !QFileInfo::exists(input))
            continue;
        const bool inputIsDir = QFileInfo(input).isDir();
        if (sameFile(folder, input) || (inputIsDir && isInside(folder, input)) || isInside(input, folder))
            throw FileError(folder, Text::tr("is or shares an input folder (%1): its files could replace inputs; choose "
                                       "a folder apart from the inputs").arg(input));
    }
}

}  // namespace aubs
