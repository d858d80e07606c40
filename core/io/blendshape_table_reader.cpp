#include "core/io/blendshape_table_reader.h"

#include "core/io/blendshape_columns.h"
#include "core/io/csv_reader.h"
#include "core/io/file_bytes.h"
#include "core/io/track_builder.h"

#include <QCoreApplication>
#include <cmath>

namespace aubs {

namespace {

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs)
};

// What differs between the wide blend-shape tables.
struct TableFlavour {
    const char *formatId;
    const char *description;
    double defaultRateHz;
    const char *defaultRateReason;
};

Track parseTable(const QByteArray &bytes, const QString &path, const ReadOptions &options, const TableFlavour &flavour)
{
    CsvReader csv(bytes, path);
    const QStringList header = csv.readHeader();
    const qint64 headerLine = csv.lineNumber();
    const int timeCol = blendShapeTimeColumn(header);
    const double timeScale = timeCol >= 0 && header[timeCol].endsWith(QLatin1String("_ms"), Qt::CaseInsensitive) ? 1e-3 : 1.0;
    const bool indexColumn = header.size() > 1 && (header[0].isEmpty() || header[0].startsWith(QLatin1String("Unnamed")));

    QStringList channelNames = header;
    if (timeCol >= 0)
        channelNames[timeCol].clear();
    if (indexColumn)
        channelNames[0].clear();
    if (const auto [a, b] = firstDuplicate(channelNames); a >= 0)
        throw FileError(path, Text::tr("column '%1' appears twice (columns %2 and %3)").arg(header[a]).arg(a + 1).arg(b + 1),
                        headerLine, b + 1);
    const BlendShapeColumns columns = keepOnly(mapBlendShapeColumns(channelNames, path, headerLine), options.channels);

    RowPlan plan;
    plan.names = header;
    plan.outputs = int(columns.channels.size());
    plan.target = columns.outputOfInput;
    for (int &t : plan.target)
        if (t < 0)
            t = RowPlan::kSkipField;
    if (timeCol >= 0)
        plan.target[size_t(timeCol)] = RowPlan::kTextField;
    if (columns.projected)
        plan.stopAfterLastUsed();

    const qint64 rowsBound = csv.countLines();
    checkAllocationFits(path, rowsBound, plan.outputs);
    TrackBuilder builder(plan.outputs, rowsBound);
    std::string_view line;
    ParsedRow row;
    int missingRows = 0;
    double lastTime = -INFINITY;
    while (csv.readLine(line)) {
        float *out = builder.appendRow(0.0, true);
        csv.parseCompleteRow(line, plan, out, row);
        if (timeCol >= 0) {
            const double t = csv.parseDoubleField(row.text[0], header[timeCol], timeCol + 1);
            if (t < lastTime)
                csv.fail(Text::tr("time %1 s is earlier than the previous row's %2 s").arg(t).arg(lastTime), timeCol + 1);
            lastTime = t;
            builder.timestamps().back() = t * timeScale;
        }
        if (row.missing > 0) {
            builder.setLastValid(false);
            ++missingRows;
        }
    }
    if (builder.rows() == 0)
        throw FileError(path, Text::tr("no data rows after the header"), headerLine + 1);

    builder.notes << Text::tr(flavour.description) + (indexColumn ? Text::tr(", leading index column skipped") : QString());
    builder.notes << mappingNotes(columns);
    if (missingRows)
        builder.notes << Text::tr("%1 rows with empty or nan cells marked invalid (NaN)").arg(missingRows);
    std::vector<double> &ts = builder.timestamps();
    double rate;
    if (timeCol >= 0) {
        const double span = ts.back() - ts.front();
        const double measured = ts.size() > 1 && span > 0 ? double(ts.size() - 1) / span : 0.0;
        rate = options.rateOverrideHz > 0 ? options.rateOverrideHz : measured;
        builder.notes << Text::tr("timestamps from column '%1'; measured rate %2 Hz").arg(header[timeCol]).arg(measured, 0, 'f', 3);
    } else {
        rate = options.rateOverrideHz > 0 ? options.rateOverrideHz : flavour.defaultRateHz;
        ts = regularTimestamps(builder.rows(), rate);
        builder.notes << (options.rateOverrideHz > 0
                              ? Text::tr("no time column: %1 Hz given by the caller").arg(rate)
                              : Text::tr("no time column: %1 Hz assumed (%2; override with the rate option)")
                                    .arg(rate)
                                    .arg(Text::tr(flavour.defaultRateReason)));
    }
    return builder.build(columns.channels, rate, TrackKind::BlendShapes, path, QLatin1String(flavour.formatId));
}

}  // namespace

int blendShapeTimeColumn(const QStringList &header)
{
    static const char *const names[] = {"time", "timestamp", "timecode", "seconds", "time_s", "t", "timestamp_ms", "time_ms"};
    for (int i = 0; i < header.size(); ++i)
        for (const char *n : names)
            if (header[i].compare(QLatin1String(n), Qt::CaseInsensitive) == 0)
                return i;
    return -1;
}

Track parsePlainBlendShapes(const QByteArray &bytes, const QString &path, const ReadOptions &options)
{
    return parseTable(bytes, path, options,
                      {"plain", QT_TRANSLATE_NOOP("aubs", "plain blend-shape CSV"), kPlainDefaultRateHz,
                       QT_TRANSLATE_NOOP("aubs", "the paper's nominal ARKit rate")});
}

Track parseMediaPipeCsv(const QByteArray &bytes, const QString &path, const ReadOptions &options)
{
    return parseTable(bytes, path, options,
                      {"mediapipe-csv", QT_TRANSLATE_NOOP("aubs", "MediaPipe blend-shape CSV"), kMediaPipeDefaultRateHz,
                       QT_TRANSLATE_NOOP("aubs", "a webcam's usual rate")});
}

}  // namespace aubs
