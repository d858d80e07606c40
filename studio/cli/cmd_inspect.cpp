// aubs inspect: what each file is (detected format) and holds: channels, samples, rate,
// duration, invalid samples and spans; videos through OpenCV; timecode tables by entries.

#include "cli_support.h"

#include "core/io/file_error.h"
#include "core/io/format.h"
#include "core/io/timecode_table.h"
#include "core/io/video_probe.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>

namespace {

using namespace aubs;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::inspect)
};

QString kindName(TrackKind k)
{
    switch (k) {
    case TrackKind::ActionUnits:
        return QStringLiteral("action_units");
    case TrackKind::BlendShapes:
        return QStringLiteral("blend_shapes");
    case TrackKind::Other:
        break;
    }
    return QStringLiteral("other");
}

QJsonObject inspectTrack(const QString &path, Format format, const ReadOptions &options)
{
    const Track t = readTrack(path, format, options);
    QJsonArray spans;
    for (const auto &[first, last] : t.invalidSpans())
        spans.append(QJsonArray{first, last});
    QJsonObject o{{QStringLiteral("path"), path},
                  {QStringLiteral("format"), t.source().format},
                  {QStringLiteral("kind"), kindName(t.kind())},
                  {QStringLiteral("channels"), t.channelCount()},
                  {QStringLiteral("channel_names"), QJsonArray::fromStringList(t.channelNames())},
                  {QStringLiteral("samples"), t.sampleCount()},
                  {QStringLiteral("rate_hz"), t.nominalRate()},
                  {QStringLiteral("measured_rate_hz"), t.measuredRate()},
                  {QStringLiteral("start_s"), t.startTime()},
                  {QStringLiteral("end_s"), t.endTime()},
                  {QStringLiteral("duration_s"), t.duration()},
                  {QStringLiteral("invalid_samples"), t.invalidCount()},
                  {QStringLiteral("invalid_spans"), spans},
                  {QStringLiteral("notes"), QJsonArray::fromStringList(t.source().notes.split(QLatin1Char('\n'), Qt::SkipEmptyParts))}};
    return o;
}

QJsonObject inspectVideo(const QString &path)
{
    const VideoInfo v = probeVideo(path);
    checkVideoComplete(v);
    return {{QStringLiteral("path"), path},
            {QStringLiteral("format"), formatId(Format::Video)},
            {QStringLiteral("channels"), 0},
            {QStringLiteral("samples"), v.frameCount},
            {QStringLiteral("rate_hz"), v.fps},
            {QStringLiteral("duration_s"), v.duration()},
            {QStringLiteral("invalid_samples"), 0},
            {QStringLiteral("width"), v.width},
            {QStringLiteral("height"), v.height},
            {QStringLiteral("resolution"), QStringLiteral("%1x%2").arg(v.width).arg(v.height)}};
}

QJsonObject inspectTimecodeTable(const QString &path)
{
    QJsonArray entries;
    for (const TimecodeEntry &e : readTimecodeTable(path))
        entries.append(QJsonObject{{QStringLiteral("name"), e.name}, {QStringLiteral("timecode"), e.text}});
    return {{QStringLiteral("path"), path},
            {QStringLiteral("format"), formatId(Format::TimecodeTable)},
            {QStringLiteral("channels"), 0},
            {QStringLiteral("samples"), entries.size()},
            {QStringLiteral("rate_hz"), 0.0},
            {QStringLiteral("duration_s"), 0.0},
            {QStringLiteral("invalid_samples"), 0},
            {QStringLiteral("entries"), entries}};
}

QString wrapped(const QStringList &items, const QString &indent)
{
    QString out, line;
    for (const QString &item : items) {
        if (!line.isEmpty() && line.size() + item.size() + 2 > 96) {
            out += line + QLatin1String(",\n") + indent;
            line.clear();
        }
        line += (line.isEmpty() ? QString() : QStringLiteral(", ")) + item;
    }
    return out + line;
}

void printText(const QJsonObject &o)
{
    const QString indent(14, QLatin1Char(' '));
    const auto row = [](const QString &key, const QString &value) {
        aubs::cli::printLine(QStringLiteral("  %1%2").arg(key, -12).arg(value));
    };
    aubs::cli::printLine(o.value(QLatin1String("path")).toString());
    const QString format = o.value(QLatin1String("format")).toString();
    row(Text::tr("format"), format);
    if (format == formatId(Format::TimecodeTable)) {
        row(Text::tr("entries"), QString::number(o.value(QLatin1String("samples")).toInt()));
        for (const QJsonValue &e : o.value(QLatin1String("entries")).toArray())
            row(QString(), QStringLiteral("%1  %2").arg(e[QLatin1String("timecode")].toString(), e[QLatin1String("name")].toString()));
        return;
    }
    if (format == formatId(Format::Video)) {
        row(Text::tr("frames"), QString::number(o.value(QLatin1String("samples")).toInt()));
        row(Text::tr("rate"), Text::tr("%1 fps").arg(o.value(QLatin1String("rate_hz")).toDouble(), 0, 'g', 8));
        row(Text::tr("duration"), Text::tr("%1 s").arg(o.value(QLatin1String("duration_s")).toDouble(), 0, 'f', 3));
        row(Text::tr("resolution"), o.value(QLatin1String("resolution")).toString());
        return;
    }
    QStringList names;
    for (const QJsonValue &n : o.value(QLatin1String("channel_names")).toArray())
        names << n.toString();
    row(Text::tr("kind"), o.value(QLatin1String("kind")).toString());
    row(Text::tr("channels"), QStringLiteral("%1: %2").arg(names.size()).arg(wrapped(names, indent)));
    row(Text::tr("samples"), QString::number(o.value(QLatin1String("samples")).toInt()));
    row(Text::tr("rate"), Text::tr("%1 Hz nominal, %2 Hz measured")
                        .arg(o.value(QLatin1String("rate_hz")).toDouble(), 0, 'g', 8)
                        .arg(o.value(QLatin1String("measured_rate_hz")).toDouble(), 0, 'f', 3));
    row(Text::tr("duration"), Text::tr("%1 s (%2 to %3 s)")
                            .arg(o.value(QLatin1String("duration_s")).toDouble(), 0, 'f', 3)
                            .arg(o.value(QLatin1String("start_s")).toDouble(), 0, 'f', 3)
                            .arg(o.value(QLatin1String("end_s")).toDouble(), 0, 'f', 3));
    const QJsonArray spans = o.value(QLatin1String("invalid_spans")).toArray();
    QStringList spanText;
    for (const QJsonValue &s : spans)
        spanText << (s[0].toInt() == s[1].toInt() ? QString::number(s[0].toInt())
                                                  : QStringLiteral("%1-%2").arg(s[0].toInt()).arg(s[1].toInt()));
    row(Text::tr("invalid"), Text::tr("%1 samples in %2 spans%3")
                           .arg(o.value(QLatin1String("invalid_samples")).toInt())
                           .arg(spans.size())
                           .arg(spanText.isEmpty() ? QString() : QStringLiteral(": ") + wrapped(spanText, indent)));
    bool first = true;
    for (const QJsonValue &n : o.value(QLatin1String("notes")).toArray()) {
        row(first ? Text::tr("notes") : QString(), n.toString());
        first = false;
    }
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("files"), Text::tr("Track, video or timecode-table files."), QStringLiteral("FILE..."));
    parser.addOption({QStringLiteral("json"), Text::tr("Print a JSON array, one object per file.")});
    parser.addOption({QStringLiteral("format"), Text::tr("Read every file as this format instead of detecting it (%1).")
                                                    .arg(QStringLiteral("openface, livelinkface, plain, emotalk-npy, "
                                                                        "mediapipe-csv, mediapipe-json, audio2face-json")),
                      QStringLiteral("id")});
    parser.addOption({QStringLiteral("rate"), Text::tr("Nominal rate in Hz for files without one (default: the format's)."),
                      QStringLiteral("hz")});
    cli::parseOrExit(parser, QStringLiteral("inspect"),
                     Text::tr("Reports what each file is and holds: detected format, channels, samples, rate (Hz), duration (s),\n"
                        "invalid samples and their spans (first-last sample index), and what the reader inferred.\n"
                        "Videos: frames, fps, duration and resolution. Exit 2 when any file cannot be read."),
                     args);
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty())
        throw cli::UsageError(Text::tr("no FILE given (see --help)"));
    ReadOptions options;
    options.rateOverrideHz = cli::numberOption(parser, QStringLiteral("rate"), cli::kRateRange, 0);
    std::optional<Format> forced;
    if (parser.isSet(QStringLiteral("format"))) {
        forced = formatFromId(parser.value(QStringLiteral("format")));
        if (!forced || !isTrackFormat(*forced))
            throw cli::UsageError(Text::tr("unknown track --format '%1'").arg(parser.value(QStringLiteral("format"))));
    }

    QJsonArray results;
    bool failed = false;
    for (const QString &path : files) {
        try {
            // A pipe can be read once: readTrack detects its format from the bytes it reads.
            const bool pipe = QFileInfo(path).exists() && !QFileInfo(path).isFile() && !QFileInfo(path).isDir();
            const Format f = forced ? *forced : pipe ? Format::Unknown : detectFormat(path);
            QJsonObject o;
            if (f == Format::Video)
                o = inspectVideo(path);
            else if (f == Format::TimecodeTable)
                o = inspectTimecodeTable(path);
            else
                o = inspectTrack(path, f, options);
            if (parser.isSet(QStringLiteral("json")))
                results.append(o);
            else
                printText(o);
        } catch (const FileError &e) {
            cli::printError(QStringLiteral("aubs inspect: %1").arg(e.toString()));
            if (parser.isSet(QStringLiteral("json")))
                results.append(QJsonObject{{QStringLiteral("path"), path}, {QStringLiteral("error"), e.toString()}});
            failed = true;
        }
    }
    if (parser.isSet(QStringLiteral("json")))
        cli::printJson(QJsonDocument(results));
    return failed ? cli::kExitBadInput : cli::kExitOk;
}

aubs::cli::CommandRegistration reg("inspect", QT_TRANSLATE_NOOP("aubs::cli::Commands", "what a file is and holds: format, channels, samples, rate, duration"), &run);

}  // namespace
