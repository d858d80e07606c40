#include "core/live/take_writer.h"

#include "core/io/atomic_write.h"
#include "core/io/blendshape_columns.h"
#include "core/io/blendshape_writer.h"
#include "core/io/file_bytes.h"
#include "core/io/file_error.h"
#include "core/io/timecode.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <cmath>

namespace aubs::live {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::live)
};

const QString kTakeJson = QStringLiteral("take.json");
const QString kFrameLog = QStringLiteral("frame_log.csv");
constexpr qint64 kTimescale = 1000000000;  // the frame log's and take.json's: nanoseconds

// The phone's frame time as the app's timecode (time of day at its integer rate).
QString timecodeOf(const FrameTime &t, int rate)
{
    double s = std::fmod(t.seconds(), 86400.0);
    if (s < 0)
        s += 86400.0;
    return formatTimecode(s, rate);
}

// Each CSV column's index in the packet's values.
const std::vector<int> &packetIndexOfCsvColumn()
{
    static const std::vector<int> map = [] {
        std::vector<int> m;
        for (const QString &c : canonicalBlendShapeOrder())
            m.push_back(int(packetChannelOrder().indexOf(c)));
        return m;
    }();
    return map;
}

QJsonObject timestamp(qint64 ns) { return QJsonObject{{QStringLiteral("value"), double(ns)}, {QStringLiteral("timescale"), double(kTimescale)}}; }

void openForAppend(QFile &f, const QString &path)
{
    f.setFileName(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Unbuffered))
        throw FileError(path, Text::tr("cannot write: %1").arg(f.errorString()));
}

void writeThrough(QFile &f, const QByteArray &bytes)
{
    if (f.write(bytes) != bytes.size())
        throw FileError(f.fileName(), Text::tr("cannot write: %1").arg(f.errorString()));
}

QJsonObject readTakeJson(const QString &dir)
{
    const QString path = QDir(dir).filePath(kTakeJson);
    if (!QFileInfo::exists(path))
        throw FileError(path, Text::tr("no take.json: not a take folder"));
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(readFileBytes(path, qint64(1) << 20), &err);
    if (!doc.isObject())
        throw FileError(path, Text::tr("not a JSON object: %1").arg(err.errorString()));
    return doc.object();
}

// Cuts a file after its last newline; returns the bytes' complete lines.
QList<QByteArray> completeLines(const QString &path, QStringList &notes)
{
    QByteArray bytes = readFileBytes(path, qint64(4) << 30);
    const qsizetype end = bytes.lastIndexOf('\n') + 1;
    if (end < bytes.size()) {
        notes << Text::tr("%1: a partial last line of %2 bytes cut").arg(QFileInfo(path).fileName()).arg(bytes.size() - end);
        QFile f(path);
        if (!f.resize(end))
            throw FileError(path, Text::tr("cannot cut the partial last line: %1").arg(f.errorString()));
        bytes.truncate(end);
    }
    QList<QByteArray> lines = bytes.split('\n');
    lines.removeLast();  // after the last newline
    return lines;
}

}  // namespace

TakeWriter::TakeWriter(const QString &dir, TakeInfo info) : m_dir(dir), m_info(std::move(info))
{
    QDir d(dir);
    if (d.exists() && !d.isEmpty())
        throw FileError(dir, Text::tr("the take folder exists and is not empty: a take is never written over another"));
    if (!QDir().mkpath(dir))
        throw FileError(dir, Text::tr("cannot create the take folder"));
    openForAppend(m_csv, csvPath());
    openForAppend(m_log, d.filePath(kFrameLog));
    writeThrough(m_csv, liveLinkFaceHeader());
}

TakeWriter::~TakeWriter() = default;  // an unfinished take stays as it is: recoverTake() completes it

QString TakeWriter::csvPath() const
{
    return QDir(m_dir).filePath(QStringLiteral("%1_%2_%3.csv").arg(fileNamePart(m_info.slate)).arg(m_info.take).arg(fileNamePart(m_info.subject)));
}

void TakeWriter::append(const Sample &sample)
{
    if (m_failed || m_finished)
        return;
    try {
        if (m_rows == 0) {
            m_rate = std::max(1, int(std::lround(sample.time.rate())));
            m_firstNs = sample.hostNs;
        }
        const QString tc = timecodeOf(sample.time, m_rate);
        float values[kValueCount];
        const std::vector<int> &from = packetIndexOfCsvColumn();
        for (size_t i = 0; i < from.size(); ++i)
            values[i] = sample.values[size_t(from[i])];
        QByteArray row;
        appendLiveLinkFaceRow(row, tc, values);
        // The log line first: a row without its log line would make the two disagree.
        writeThrough(m_log, "B," + QByteArray::number(m_rows) + ',' + QByteArray::number(sample.hostNs) + ',' +
                                QByteArray::number(kTimescale) + ',' + tc.toLatin1() + ",0\n");
        writeThrough(m_csv, row);
        if (m_rows == 0) {
            m_firstTimecode = tc;
            writeTakeJson(true);
        }
        ++m_rows;
        m_lastNs = sample.hostNs;
        m_lastTimecode = tc;
    } catch (const FileError &) {
        m_failed = true;
        throw;
    }
}

void TakeWriter::finish()
{
    if (m_finished)
        return;
    m_csv.close();
    m_log.close();
    m_finished = true;
    if (m_failed && m_rows > 0)
        (void)recoverTake(m_dir);  // the failed row may have left a log line or part of a row
    else if (m_rows > 0)
        writeTakeJson(false);
}

void TakeWriter::writeTakeJson(bool recording)
{
    QJsonObject o{{QStringLiteral("version"), 1},
                  {QStringLiteral("appVersion"), QStringLiteral("aubs-studio %1").arg(QLatin1String(AUBS_VERSION))},
                  {QStringLiteral("slate"), m_info.slate},
                  {QStringLiteral("take"), m_info.take},
                  {QStringLiteral("subject"), m_info.subject},
                  {QStringLiteral("deviceId"), m_info.deviceId},
                  {QStringLiteral("date"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                  {QStringLiteral("videoTargetFrameRate"), m_rate},
                  {QStringLiteral("csv"), QFileInfo(csvPath()).fileName()},
                  {QStringLiteral("startTimecode"), m_firstTimecode},
                  {QStringLiteral("startTimestamp"), timestamp(m_firstNs)}};
    if (recording) {
        o.insert(QStringLiteral("aubsRecording"), true);
    } else {
        o.insert(QStringLiteral("frames"), double(m_rows));
        o.insert(QStringLiteral("endTimecode"), m_lastTimecode);
        o.insert(QStringLiteral("endTimestamp"), timestamp(m_lastNs));
    }
    writeFileAtomically(QDir(m_dir).filePath(kTakeJson), QJsonDocument(o).toJson());
}

QString fileNamePart(const QString &text)
{
    static const QRegularExpression unsafe(QStringLiteral("[^A-Za-z0-9_-]"));
    return QString(text).replace(unsafe, QStringLiteral("_"));
}

QString takeCsvPath(const QString &dir)
{
    return QDir(dir).filePath(readTakeJson(dir).value(QStringLiteral("csv")).toString());
}

bool takeInProgress(const QString &dir)
{
    try {
        return readTakeJson(dir).value(QStringLiteral("aubsRecording")).toBool(false);
    } catch (const FileError &) {
        return false;
    }
}

QStringList recoverTake(const QString &dir)
{
    QJsonObject o = readTakeJson(dir);
    const QString csvName = o.value(QStringLiteral("csv")).toString();
    if (csvName.isEmpty() || csvName.contains(QLatin1Char('/')))
        throw FileError(QDir(dir).filePath(kTakeJson), Text::tr("no 'csv' naming the take's CSV: not a take recorded by aubs"));
    const QString csvPath = QDir(dir).filePath(csvName), logPath = QDir(dir).filePath(kFrameLog);
    QStringList notes;
    QList<QByteArray> rows = completeLines(csvPath, notes);
    QList<QByteArray> log = completeLines(logPath, notes);
    const qsizetype dataRows = std::max<qsizetype>(0, rows.size() - 1);  // after the header
    // The log line of a row is written first: a log one line longer lost its row to the kill.
    if (log.size() > dataRows) {
        QByteArray kept;
        for (qsizetype i = 0; i < dataRows; ++i)
            kept += log[i] + '\n';
        writeFileAtomically(logPath, kept);
        notes << Text::tr("frame_log.csv: %1 line(s) without their row dropped").arg(log.size() - dataRows);
        log = log.mid(0, dataRows);
    } else if (log.size() < dataRows) {
        throw FileError(logPath, Text::tr("%1 lines for %2 rows: the frame log was not written by aubs").arg(log.size()).arg(dataRows));
    }
    if (!log.isEmpty()) {
        const QList<QByteArray> last = log.last().split(',');
        if (last.size() >= 5) {
            o.insert(QStringLiteral("endTimecode"), QString::fromLatin1(last[4]));
            o.insert(QStringLiteral("endTimestamp"), timestamp(last[2].toLongLong()));
        }
    }
    o.remove(QStringLiteral("aubsRecording"));
    o.insert(QStringLiteral("frames"), double(dataRows));
    writeFileAtomically(QDir(dir).filePath(kTakeJson), QJsonDocument(o).toJson());
    notes << Text::tr("take recovered: %1 rows").arg(dataRows);
    return notes;
}

QStringList recoverUnfinishedTakes(const QString &root)
{
    QStringList report;
    const auto visit = [&](const QString &dir) {
        if (!takeInProgress(dir))
            return;
        try {
            report << Text::tr("%1: %2").arg(QDir::toNativeSeparators(dir), recoverTake(dir).join(QLatin1String("; ")));
        } catch (const FileError &e) {
            report << Text::tr("%1: not recovered: %2").arg(QDir::toNativeSeparators(dir), e.toString());
        }
    };
    const QDir r(root);
    for (const QString &take : r.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QDir t(r.filePath(take));
        visit(t.path());
        for (const QString &subject : t.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
            visit(t.filePath(subject));
    }
    return report;
}

}  // namespace aubs::live
