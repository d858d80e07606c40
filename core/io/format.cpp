#include "core/io/format.h"

#include "core/io/csv_reader.h"
#include "core/io/file_bytes.h"
#include "core/io/livelinkface_reader.h"
#include "core/io/openface_reader.h"
#include "core/io/blendshape_columns.h"
#include "core/io/blendshape_table_reader.h"
#include "core/io/emotalk_npy_reader.h"
#include "core/io/json_blendshape_readers.h"
#include "core/model/name_normaliser.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <sys/stat.h>
#include <array>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

constexpr qint64 kReusableBufferBytes = qint64(64) << 20;

struct FormatName {
    Format format;
    const char *id;
};
constexpr std::array kFormatNames{
    FormatName{Format::Unknown, "unknown"},
    FormatName{Format::OpenFace, "openface"},
    FormatName{Format::LiveLinkFace, "livelinkface"},
    FormatName{Format::PlainBlendShapes, "plain"},
    FormatName{Format::EmoTalkNpy, "emotalk-npy"},
    FormatName{Format::MediaPipeCsv, "mediapipe-csv"},
    FormatName{Format::MediaPipeJson, "mediapipe-json"},
    FormatName{Format::Audio2FaceJson, "audio2face-json"},
    FormatName{Format::Video, "video"},
    FormatName{Format::TimecodeTable, "timecode-table"},
};

bool hasVideoExtension(const QString &path)
{
    static const QStringList exts = {QStringLiteral("mp4"), QStringLiteral("mov"), QStringLiteral("m4v"),
                                     QStringLiteral("mkv"), QStringLiteral("webm"), QStringLiteral("avi"),
                                     QStringLiteral("wmv"), QStringLiteral("mpg"), QStringLiteral("mpeg"),
                                     QStringLiteral("ts"), QStringLiteral("3gp")};
    return exts.contains(QFileInfo(path).suffix().toLower());
}

// Container signatures: ISO BMFF (mp4, mov), RIFF AVI, EBML (mkv, webm), ASF (wmv).
bool hasVideoSignature(const QByteArray &h)
{
    return (h.size() >= 12 && h.mid(4, 4) == "ftyp") || (h.size() >= 12 && h.startsWith("RIFF") && h.mid(8, 4) == "AVI ") ||
           h.startsWith("\x1A\x45\xDF\xA3") || h.startsWith("\x30\x26\xB2\x75\x8E\x66\xCF\x11");
}

Format detectJson(const QByteArray &head)
{
    if (head.contains("\"weightMat\"") || head.contains("\"facsNames\""))
        return Format::Audio2FaceJson;
    if (head.contains("\"categoryName\"") || head.contains("\"category_name\"") || head.contains("\"blendshapes\"") ||
        head.contains("\"faceBlendshapes\""))
        return Format::MediaPipeJson;
    return Format::Unknown;
}

Format detectCsv(const QByteArray &head, const QString &path)
{
    try {
        CsvReader csv(head, path);
        const QStringList header = csv.readHeader();
        const auto has = [&](const char *n) {
            for (const QString &h : header)
                if (h.compare(QLatin1String(n), Qt::CaseInsensitive) == 0)
                    return true;
            return false;
        };
        if (has("Filename") && has("Timecode") && header.size() <= 3)
            return Format::TimecodeTable;
        if (looksLikeLiveLinkFaceHeader(header))
            return Format::LiveLinkFace;
        if (looksLikeOpenFaceHeader(header))
            return Format::OpenFace;
        // Throws when no blend shape maps (Unknown), or when some do but the header is wrong (two
        // columns for one shape): then it is a plain file, whose reader says what is wrong.
        BlendShapeColumns columns;
        try {
            columns = mapBlendShapeColumns(header, path);
        } catch (const FileError &) {
            const bool someMap = std::any_of(header.begin(), header.end(), [](const QString &h) {
                return names::blendShape(h.trimmed()).has_value();
            });
            return someMap ? Format::PlainBlendShapes : Format::Unknown;
        }
        if (has("Timecode")) {
            // A Timecode column of HH:MM:SS:FF or date-times is Live Link Face without its count
            // column (the paper's preprocessed captures); seconds make it a plain file.
            std::vector<std::string_view> fields;
            const int tc = int(std::find_if(header.begin(), header.end(), [](const QString &h) {
                               return h.compare(QLatin1String("Timecode"), Qt::CaseInsensitive) == 0;
                           }) - header.begin());
            if (csv.readRow(fields) && size_t(tc) < fields.size()) {
                const std::string_view cell = fields[size_t(tc)];
                if (cell.find(':') != std::string_view::npos)
                    return Format::LiveLinkFace;
            }
        }
        if (!columns.ignored.isEmpty() || has("timestamp_ms"))
            return Format::MediaPipeCsv;
        return Format::PlainBlendShapes;
    } catch (const FileError &) {
        return Format::Unknown;
    }
}

}  // namespace

QString formatId(Format f)
{
    for (const FormatName &n : kFormatNames)
        if (n.format == f)
            return QLatin1String(n.id);
    return QStringLiteral("unknown");
}

std::optional<Format> formatFromId(const QString &id)
{
    for (const FormatName &n : kFormatNames)
        if (id == QLatin1String(n.id))
            return n.format;
    return std::nullopt;
}

bool isTrackFormat(Format f)
{
    return f != Format::Unknown && f != Format::Video && f != Format::TimecodeTable;
}

Format detectFormatFromBytes(const QByteArray &head, const QString &path)
{
    if (head.startsWith("\x93NUMPY"))
        return Format::EmoTalkNpy;
    if (hasVideoSignature(head))
        return Format::Video;
    qsizetype i = head.startsWith("\xEF\xBB\xBF") ? 3 : 0;
    while (i < head.size() && (head[i] == ' ' || head[i] == '\n' || head[i] == '\r' || head[i] == '\t'))
        ++i;
    if (i < head.size() && (head[i] == '{' || head[i] == '['))
        return detectJson(head);
    const Format csv = detectCsv(head, path);
    if (csv != Format::Unknown)
        return csv;
    // A container OpenCV may still open whose signature is not among the common ones above.
    return hasVideoExtension(path) && head.contains('\0') ? Format::Video : Format::Unknown;
}

Format detectFormat(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Format::Unknown;
    return detectFormatFromBytes(f.read(64 * 1024), path);
}

Track parseTrack(const QByteArray &bytes, const QString &path, Format format, const ReadOptions &options)
{
    if (format == Format::Unknown)
        format = detectFormatFromBytes(bytes.left(64 * 1024), path);
    switch (format) {
    case Format::OpenFace:
        return parseOpenFace(bytes, path, options);
    case Format::LiveLinkFace:
        return parseLiveLinkFace(bytes, path, options);
    case Format::PlainBlendShapes:
        return parsePlainBlendShapes(bytes, path, options);
    case Format::EmoTalkNpy:
        return parseEmoTalkNpy(bytes, path, options);
    case Format::MediaPipeCsv:
        return parseMediaPipeCsv(bytes, path, options);
    case Format::MediaPipeJson:
        return parseMediaPipeJson(bytes, path, options);
    case Format::Audio2FaceJson:
        return parseAudio2FaceJson(bytes, path, options);
    case Format::Video:
        throw FileError(path, Text::tr("a video, not a track (probe it with probeVideo)"));
    case Format::TimecodeTable:
        throw FileError(path, Text::tr("a timecode table (Filename, Timecode), not a track"));
    case Format::Unknown:
        throw FileError(path, Text::tr("unrecognised format: expected an OpenFace, Live Link Face, blend-shape CSV, "
                                 "EmoTalk .npy, MediaPipe or Audio2Face file"));
    }
    throw FileError(path, Text::tr("unknown format"));
}

Track readTrack(const QString &path, Format format, const ReadOptions &options)
{
    // One open and one read: the head decides the format, the rest follows for tracks.
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw FileError(path, Text::tr("cannot open: %1").arg(f.errorString()));
    if (f.isSequential()) {
        // A FIFO or a process substitution (<(...)) has no size to ask: read it to its end, bounded.
        // A device (/dev/zero, /dev/urandom) has no end: refused.
        struct stat st {};
        if (::fstat(f.handle(), &st) == 0 && (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)))
            throw FileError(path, Text::tr("is a device, not a file"));
        QByteArray all;
        for (;;) {
            const QByteArray chunk = f.read(1 << 20);
            if (chunk.isEmpty())
                break;
            all += chunk;
            checkFileSize(path, all.size(), kMaxTextFileBytes);
        }
        if (f.error() != QFileDevice::NoError)
            throw FileError(path, Text::tr("read error: %1").arg(f.errorString()));
        if (all.isEmpty())
            throw FileError(path, Text::tr("the pipe (FIFO) gave no data"));
        return parseTrack(all, path, format, options);
    }
    const qint64 size = f.size();
    // Fresh memory costs a page fault per 4 KiB (expensive in VMs): a batch of 1,500 files spent
    // more time faulting than parsing. So each thread reuses one buffer for files up to 64 MiB;
    // the parsers keep no reference to the bytes once they return.
    thread_local QByteArray reusable;
    QByteArray local;
    QByteArray &bytes = size <= kReusableBufferBytes ? reusable : local;
    bytes.resize(std::min<qint64>(size, 64 * 1024));
    qint64 got = f.read(bytes.data(), bytes.size());
    if (format == Format::Unknown)
        format = detectFormatFromBytes(bytes, path);
    if (!isTrackFormat(format))
        return parseTrack(QByteArray(), path, format, options);  // throws the reason
    checkFileSize(path, size, kMaxTextFileBytes);
    if (got == bytes.size() && size > got) {
        bytes.resize(size);
        const qint64 rest = f.read(bytes.data() + got, size - got);
        got = rest < 0 ? -1 : got + rest;
    }
    if (got != size)
        throw FileError(path, Text::tr("read error: %1").arg(f.errorString()));
    if (format == Format::LiveLinkFace)
        return parseLiveLinkFace(bytes, path, options, readLiveLinkTake(path));
    return parseTrack(bytes, path, format, options);
}

}  // namespace aubs
