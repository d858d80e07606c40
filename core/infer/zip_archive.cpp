#include "core/infer/zip_archive.h"

#include "core/io/file_error.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <unzip.h>

namespace aubs::infer {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::infer::ZipArchive)
};

}  // namespace

ZipArchive::ZipArchive(const QString &path) : m_path(path)
{
    if (!QFileInfo(path).isFile())
        throw FileError(path, Text::tr("file not found"));
    m_zip = unzOpen64(QFile::encodeName(path).constData());
    if (!m_zip)
        throw FileError(path, Text::tr("not a zip archive (PyTorch checkpoints written by torch.save since "
                                 "PyTorch 1.6 are zip files; the older format is not read)"));
    for (int rc = unzGoToFirstFile(m_zip); rc == UNZ_OK; rc = unzGoToNextFile(m_zip)) {
        unz_file_info64 info;
        char name[1024];
        if (unzGetCurrentFileInfo64(m_zip, &info, name, sizeof name, nullptr, 0, nullptr, 0) != UNZ_OK) {
            unzClose(m_zip);
            throw FileError(path, Text::tr("unreadable zip directory entry"));
        }
        m_names << QString::fromUtf8(name);
        m_sizes.push_back(qint64(info.uncompressed_size));
    }
}

ZipArchive::~ZipArchive()
{
    unzClose(m_zip);
}

qint64 ZipArchive::declaredSize(const QString &name) const
{
    const qsizetype i = m_names.indexOf(name);
    return i < 0 ? -1 : m_sizes[size_t(i)];
}

QByteArray ZipArchive::read(const QString &name, qint64 maxBytes) const
{
    const qint64 declared = declaredSize(name);
    if (declared < 0)
        throw FileError(m_path, Text::tr("zip entry %1 is missing").arg(name));
    if (declared > maxBytes)
        throw FileError(m_path, Text::tr("zip entry %1 declares %2 bytes, more than the %3 allowed")
                                    .arg(name).arg(declared).arg(maxBytes));
    if (unzLocateFile(m_zip, name.toUtf8().constData(), 1) != UNZ_OK || unzOpenCurrentFile(m_zip) != UNZ_OK)
        throw FileError(m_path, Text::tr("zip entry %1 cannot be opened").arg(name));
    QByteArray bytes(qsizetype(declared), Qt::Uninitialized);
    const int got = declared > 0 ? unzReadCurrentFile(m_zip, bytes.data(), unsigned(declared)) : 0;
    char extra;
    const int more = unzReadCurrentFile(m_zip, &extra, 1);  // inflating past the declared size is a forgery
    const int closed = unzCloseCurrentFile(m_zip);           // UNZ_CRCERROR when the bytes are corrupt
    if (got != declared || more != 0)
        throw FileError(m_path, Text::tr("zip entry %1 is truncated or larger than its declared %2 bytes")
                                    .arg(name).arg(declared));
    if (closed != UNZ_OK)
        throw FileError(m_path, Text::tr("zip entry %1 fails its CRC check").arg(name));
    return bytes;
}

}  // namespace aubs::infer
