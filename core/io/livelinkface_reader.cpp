#include "core/io/livelinkface_reader.h"

#include "core/io/blendshape_columns.h"
#include "core/io/csv_reader.h"
#include "core/io/file_bytes.h"
#include "core/io/timecode.h"
#include "core/io/track_builder.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <charconv>
#include <cmath>
#include <map>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

int indexOfCaseless(const QStringList &header, QLatin1String name)
{
    for (int i = 0; i < header.size(); ++i)
        if (header[i].compare(name, Qt::CaseInsensitive) == 0)
            return i;
    return -1;
}

int countColumn(const QStringList &header) { return indexOfCaseless(header, QLatin1String("BlendShapeCount")); }

// pandas writes its index as a first column with an empty name (or "Unnamed: 0").
bool isIndexColumnName(const QString &name)
{
    return name.isEmpty() || name.startsWith(QLatin1String("Unnamed")) || name == QLatin1String("index");
}

// The smallest common timecode rate above the largest frame number seen.
double rateAbove(int maxFrame)
{
    for (double r : {24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 120.0})
        if (maxFrame < r)
            return r;
    return 0.0;
}

}  // namespace

std::optional<LiveLinkTake> readLiveLinkTake(const QString &csvPath)
{
    const QString takePath = QFileInfo(csvPath).dir().filePath(QStringLiteral("take.json"));
    if (!QFileInfo::exists(takePath))
        return std::nullopt;
    const QByteArray bytes = readFileBytes(takePath, qint64(16) << 20);
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject())
        throw FileError(takePath, Text::tr("not a JSON object: %1 at byte %2").arg(err.errorString()).arg(err.offset));
    const QJsonObject o = doc.object();
    LiveLinkTake take;
    take.path = takePath;
    const double fps = o.value(QLatin1String("videoTargetFrameRate")).toDouble(0.0);
    take.fps = fps > 0 && fps <= 1000 ? fps : 0.0;
    take.frames = o.value(QLatin1String("frames")).toInt(0);
    return take;
}

std::optional<LiveLinkFrameLog> readLiveLinkFrameLog(const QString &csvPath)
{
    const QString logPath = QFileInfo(csvPath).dir().filePath(QStringLiteral("frame_log.csv"));
    if (!QFileInfo::exists(logPath))
        return std::nullopt;
    CsvReader csv = CsvReader::open(logPath);
    csv.setDelimiter(',');
    LiveLinkFrameLog log;
    log.path = logPath;
    const auto integer = [&](std::string_view f, int column, const char *what) {
        qint64 v = 0;
        const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
        if (ec != std::errc() || end != f.data() + f.size())
            csv.fail(Text::tr("expected a whole number (%1), found '%2'").arg(QLatin1String(what), fieldText(f)), column);
        return v;
    };
    std::vector<std::string_view> fields;
    while (csv.readRow(fields)) {
        if (fields.size() < 4)
            csv.fail(Text::tr("expected KIND,index,timestamp,timescale,... (at least 4 fields), found %1").arg(fields.size()));
        if (fields[0] != "B")
            continue;  // video frames (V) and audio start (A): the reader uses the blend-shape rows
        const qint64 index = integer(fields[1], 2, "index");
        const qint64 value = integer(fields[2], 3, "timestamp");
        const qint64 timescale = integer(fields[3], 4, "timescale");
        if (index != qint64(log.value.size()))
            csv.fail(Text::tr("expected blend-shape row index %1, found %2").arg(log.value.size()).arg(index), 2);
        if (timescale <= 0 || (log.timescale && timescale != log.timescale))
            csv.fail(Text::tr("expected the timescale %1 of the first row (a positive number), found %2").arg(log.timescale).arg(timescale), 4);
        if (!log.value.empty() && value < log.value.back())
            csv.fail(Text::tr("timestamp is earlier than the previous row's"), 3);
        log.timescale = timescale;
        log.value.push_back(value);
    }
    return log;
}

LiveLinkSidecars readLiveLinkSidecars(const QString &csvPath)
{
    LiveLinkSidecars s;
    try {
        s.take = readLiveLinkTake(csvPath);
    } catch (const FileError &e) {
        s.notes << Text::tr("take.json ignored: %1").arg(e.toString());
    }
    try {
        s.frameLog = readLiveLinkFrameLog(csvPath);
    } catch (const FileError &e) {
        s.notes << Text::tr("frame_log.csv ignored: %1").arg(e.toString());
    }
    if (s.take && !(s.take->fps > 0))
        s.notes << Text::tr("%1 has no positive 'videoTargetFrameRate': timecode rate inferred").arg(s.take->path);
    return s;
}

bool looksLikeLiveLinkFaceHeader(const QStringList &header)
{
    return indexOfCaseless(header, QLatin1String("Timecode")) >= 0 && countColumn(header) >= 0;
}

Track parseLiveLinkFace(const QByteArray &bytes, const QString &path, const ReadOptions &options,
                        const LiveLinkSidecars &sidecars)
{
    const std::optional<LiveLinkTake> &take = sidecars.take;
    CsvReader csv(bytes, path);
    const QStringList header = csv.readHeader();
    const qint64 headerLine = csv.lineNumber();
    const int tcCol = indexOfCaseless(header, QLatin1String("Timecode"));
    const int countCol = countColumn(header);
    if (tcCol < 0)
        throw FileError(path, Text::tr("no 'Timecode' column: not a Live Link Face CSV"), headerLine);
    const bool indexColumn = tcCol == 1 && isIndexColumnName(header[0]);

    QStringList channelNames = header;
    channelNames[tcCol].clear();
    if (countCol >= 0)
        channelNames[countCol].clear();
    if (indexColumn)
        channelNames[0].clear();
    const BlendShapeColumns columns = keepOnly(mapBlendShapeColumns(channelNames, path, headerLine), options.channels);

    RowPlan plan;
    plan.names = header;
    plan.outputs = int(columns.channels.size());
    plan.target.assign(size_t(header.size()), RowPlan::kSkipField);
    for (int i = 0; i < header.size(); ++i)
        plan.target[size_t(i)] = columns.outputOfInput[size_t(i)];
    plan.target[size_t(tcCol)] = RowPlan::kTextField;
    if (countCol >= 0)
        plan.target[size_t(countCol)] = RowPlan::kTextField;
    if (columns.projected)
        plan.stopAfterLastUsed();
    const size_t tcText = countCol >= 0 && countCol < tcCol ? 1 : 0;
    const size_t countText = 1 - tcText;

    const qint64 rowsBound = csv.countLines();
    checkAllocationFits(path, rowsBound, plan.outputs);
    TrackBuilder builder(plan.outputs, rowsBound);

    // Timecodes are resolved after all rows are read: the rate may have to be inferred from them.
    std::vector<Timecode> timecodes;
    std::vector<double> dateTimes;
    std::vector<qint64> lines;  // of each row, for errors found after reading
    bool datetimeMode = false;
    int zeroCount = 0, missingRows = 0;
    std::string_view line;
    ParsedRow row;
    while (csv.readLine(line)) {
        float *out = builder.appendRow(0.0, true);
        csv.parseRow(line, plan, out, row);
        lines.push_back(csv.lineNumber());
        const std::string_view tcField = row.text[tcText];
        if (builder.rows() == 1)
            datetimeMode = tcField.find('-') != std::string_view::npos;
        if (datetimeMode) {
            const auto t = parseDateTimeSeconds(tcField);
            if (!t)
                csv.fail(Text::tr("expected a date-time YYYY-MM-DD HH:MM:SS.ffffff in column 'Timecode' like the first row, found '%1'")
                             .arg(fieldText(tcField)),
                         tcCol + 1);
            dateTimes.push_back(*t);
        } else {
            const auto tc = parseTimecode(tcField);
            if (!tc)
                csv.fail(Text::tr("expected a timecode HH:MM:SS:FF.sss in column 'Timecode', found '%1'").arg(fieldText(tcField)),
                         tcCol + 1);
            timecodes.push_back(*tc);
        }
        bool valid = true;
        if (countCol >= 0) {
            const std::string_view c = row.text[countText];
            int count = -1;
            const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), count);
            if (ec != std::errc() || end != c.data() + c.size() || count < 0)
                csv.fail(Text::tr("expected a non-negative whole number in column '%1', found '%2'").arg(header[countCol], fieldText(c)),
                         countCol + 1);
            if (count == 0) {
                // Tracking lost: Live Link Face writes the timecode and a count of 0, no values.
                valid = false;
                ++zeroCount;
            }
        }
        if (row.missing > 0 && valid) {
            valid = false;
            ++missingRows;
        }
        builder.setLastValid(valid);
    }
    if (builder.rows() == 0)
        throw FileError(path, Text::tr("no data rows after the header"), headerLine + 1);

    builder.notes << Text::tr("Live Link Face CSV, header '%1'%2").arg(countCol >= 0 ? header[countCol] : Text::tr("without a count column"),
                                                               indexColumn ? Text::tr(", leading index column skipped") : QString());
    builder.notes << mappingNotes(columns);
    builder.notes << sidecars.notes;
    if (zeroCount)
        builder.notes << Text::tr("%1 rows with %2 = 0 (tracking lost) marked invalid, values NaN").arg(zeroCount).arg(header[countCol]);
    if (missingRows)
        builder.notes << Text::tr("%1 rows with missing values marked invalid (missing cells are NaN)").arg(missingRows);

    std::vector<double> &ts = builder.timestamps();
    double rate = 0.0;
    if (datetimeMode) {
        for (size_t i = 0; i < ts.size(); ++i) {
            ts[i] = dateTimes[i] - dateTimes[0];
            if (i > 0 && ts[i] < ts[i - 1])
                throw FileError(path, Text::tr("date-time is earlier than the previous row's"), lines[i], tcCol + 1);
        }
        const double measured = builder.rows() > 1 && ts.back() > 0 ? (builder.rows() - 1) / ts.back() : 0.0;
        const double standard = nearStandardRate(measured);
        rate = standard > 0 ? standard : measured;
        builder.notes << Text::tr("date-time timecodes (the paper's preprocessed layout); measured %1 Hz, nominal %2 Hz")
                             .arg(measured, 0, 'f', 3)
                             .arg(rate);
    } else {
        double tcRate = take ? take->fps : 0.0;
        int maxFrame = 0;
        for (const Timecode &tc : timecodes)
            maxFrame = std::max(maxFrame, tc.frames);
        if (tcRate > 0 && maxFrame >= tcRate) {
            builder.notes << Text::tr("%1 ignored: its %2 fps has no frame number %3").arg(take->path).arg(tcRate).arg(maxFrame);
            tcRate = 0;
        }
        if (tcRate > 0) {
            builder.notes << Text::tr("timecode rate %1 fps from %2").arg(tcRate).arg(take->path);
        } else {
            tcRate = rateAbove(maxFrame);
            if (tcRate <= 0)
                throw FileError(path, Text::tr("frame number %1 is above any timecode rate (at most 120 fps)").arg(maxFrame), 0, tcCol + 1);
            const bool spansSecond = timecodes.back().secondOfDay() != timecodes.front().secondOfDay();
            builder.notes << Text::tr("timecode rate %1 fps inferred from the largest frame number %2%3")
                                 .arg(tcRate)
                                 .arg(maxFrame)
                                 .arg(spansSecond ? QString() : Text::tr("; uncertain: the take is shorter than one second"));
            if (!take)
                builder.notes.last().append(Text::tr(" (no take.json)"));
        }
        // Seconds since the first row, whole seconds and frames apart so that no precision is
        // lost to the ~50,000 s of time of day; a timecode more than 12 h earlier than the
        // previous one has wrapped past midnight.
        const Timecode &first = timecodes.front();
        double dayOffset = 0.0;
        int wraps = 0;
        std::map<long long, int> steps;  // frame steps between rows -> count
        for (size_t i = 0; i < ts.size(); ++i) {
            const Timecode &tc = timecodes[i];
            double t = double(tc.secondOfDay() - first.secondOfDay()) + dayOffset +
                       ((tc.frames - first.frames) + (tc.subframe - first.subframe)) / tcRate;
            if (i > 0 && t < ts[i - 1] - 12 * 3600) {
                dayOffset += 86400.0;
                t += 86400.0;
                ++wraps;
            }
            ts[i] = t;
            if (i > 0) {
                if (ts[i] < ts[i - 1] - 0.5 / tcRate)
                    throw FileError(path, Text::tr("timecode is earlier than the previous row's"), lines[i], tcCol + 1);
                ++steps[std::llround((ts[i] - ts[i - 1]) * tcRate)];
            }
        }
        if (wraps)
            builder.notes << Text::tr("timecode wraps past midnight %1 time(s): continued on the next day").arg(wraps);
        // The usual step between rows says how many timecode frames one sample takes: 2 for the
        // 30-samples-per-second captures on a 60 fps timecode.
        long long step = 1;
        int best = 0;
        for (const auto &[s, n] : steps)
            if (n > best && s > 0) {
                best = n;
                step = s;
            }
        rate = tcRate / double(step);
        if (step > 1)
            builder.notes << Text::tr("rows step %1 timecode frames: %2 samples/s on a %3 fps timecode").arg(step).arg(rate).arg(tcRate);
        // The frame log's host clock is exact where the timecode is rounded (and keeps the
        // phone's dropped frames as gaps): it gives the times when it has one line per row.
        if (const auto &log = sidecars.frameLog) {
            if (log->value.size() == ts.size()) {
                for (size_t i = 0; i < ts.size(); ++i)
                    ts[i] = double(log->value[i] - log->value[0]) / double(log->timescale);
                builder.notes << Text::tr("row times from the host clock in %1").arg(log->path);
            } else {
                builder.notes << Text::tr("%1 ignored: %2 blend-shape lines for %3 rows").arg(log->path).arg(log->value.size()).arg(ts.size());
            }
        }
        if (builder.rows() > 1 && ts.back() > 0)
            builder.notes << Text::tr("measured rate %1 Hz ((N - 1) / span)").arg((builder.rows() - 1) / ts.back(), 0, 'f', 3);
        builder.notes << Text::tr("starts at timecode %1").arg(QString::fromLatin1("%1:%2:%3:%4")
                                                           .arg(timecodes.front().hours, 2, 10, QLatin1Char('0'))
                                                           .arg(timecodes.front().minutes, 2, 10, QLatin1Char('0'))
                                                           .arg(timecodes.front().seconds, 2, 10, QLatin1Char('0'))
                                                           .arg(timecodes.front().frames, 2, 10, QLatin1Char('0')));
    }
    if (options.rateOverrideHz > 0) {
        rate = options.rateOverrideHz;
        builder.notes << Text::tr("nominal rate %1 Hz given by the caller").arg(rate);
    }
    return builder.build(columns.channels, rate, TrackKind::BlendShapes, path, QStringLiteral("livelinkface"));
}

}  // namespace aubs
