// aubs annotate: automatic tiers written as an ELAN file (a starting point a coder corrects),
// ELAN files exported as ELAN-style tab-delimited text, and a summary of an ELAN file.

#include "cli_support.h"

#include "core/annotation/auto_annotate.h"
#include "core/annotation/eaf.h"
#include "core/annotation/facs.h"
#include "core/annotation/tab_export.h"
#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/io/format.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QUrl>

namespace {

using namespace aubs;
using namespace aubs::annotation;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::annotate)
};

void printNotes(const QString &path, const QStringList &notes)
{
    for (const QString &n : notes)
        cli::printError(QStringLiteral("%1: %2").arg(path, n));
}

// Adds a tier, reporting a track that lacks what the tier needs as bad input in that file.
template <typename Make>
void addTier(AnnotationSet &set, const QString &path, Make make)
{
    try {
        set.addTier(make());
    } catch (const std::invalid_argument &e) {
        throw FileError(path, QString::fromUtf8(e.what()));
    }
}

int runAuto(const QCommandLineParser &parser)
{
    const QString out = parser.value(QStringLiteral("out"));
    if (out.isEmpty())
        throw cli::UsageError(Text::tr("auto needs --out FILE.eaf"));
    const bool prediction = parser.isSet(QStringLiteral("prediction"));
    if (prediction != parser.isSet(QStringLiteral("ground-truth")))
        throw cli::UsageError(Text::tr("--prediction and --ground-truth go together"));
    if (!prediction && !parser.isSet(QStringLiteral("openface")) && !parser.isSet(QStringLiteral("tracking")))
        throw cli::UsageError(Text::tr("give --openface, --tracking, or --prediction with --ground-truth"));
    refuseOutputOntoInputs(out, {parser.value(QStringLiteral("openface")), parser.value(QStringLiteral("tracking")),
                                 parser.value(QStringLiteral("prediction")), parser.value(QStringLiteral("ground-truth")),
                                 parser.value(QStringLiteral("media"))});
    AnnotationSet set;
    set.eaf.author = QStringLiteral("aubs annotate auto");
    if (parser.isSet(QStringLiteral("openface"))) {
        const QString path = parser.value(QStringLiteral("openface"));
        const Track track = readTrack(path, Format::OpenFace);
        set.vocabularies.append(facs::vocabulary());
        const double minDuration = cli::numberOption(parser, QStringLiteral("min-duration"), {0, 3600}, 0.1);
        addTier(set, path, [&] { return openFacePresenceTier(track, minDuration); });
        addTier(set, path, [&] { return trackingLostTier(track, Text::tr("OpenFace tracking lost")); });
    }
    if (parser.isSet(QStringLiteral("tracking"))) {
        const QString path = parser.value(QStringLiteral("tracking"));
        const Track track = readTrack(path);
        addTier(set, path, [&] { return trackingLostTier(track, Text::tr("tracking lost: %1").arg(QFileInfo(path).fileName())); });
    }
    if (prediction) {
        const QString predPath = parser.value(QStringLiteral("prediction"));
        const Track pred = readTrack(predPath);
        const Track truth = readTrack(parser.value(QStringLiteral("ground-truth")));
        const double threshold = cli::numberOption(parser, QStringLiteral("threshold"), {0, 1000}, 0.1);
        addTier(set, predPath, [&] { return predictionErrorTier(pred, truth, threshold); });
    }
    if (parser.isSet(QStringLiteral("media"))) {
        const QString media = parser.value(QStringLiteral("media"));
        MediaDescriptor m;
        m.url = QUrl::fromLocalFile(QFileInfo(media).absoluteFilePath()).toString();
        m.relativeUrl = QStringLiteral("./") + QFileInfo(media).fileName();
        m.mimeType = media.endsWith(QLatin1String(".wav"), Qt::CaseInsensitive) ? QStringLiteral("audio/x-wav")
                                                                                : QStringLiteral("video/mp4");
        set.media.append(m);
    }
    QStringList notes;
    writeEaf(set, out, &notes);
    printNotes(out, notes);
    for (const Tier &t : set.tiers)
        cli::printLine(Text::tr("%1: %2 annotations").arg(t.name).arg(t.size()));
    cli::printLine(Text::tr("wrote %1").arg(out));
    return cli::kExitOk;
}

int runExport(const QCommandLineParser &parser)
{
    const QString eaf = parser.value(QStringLiteral("eaf"));
    const QString out = parser.value(QStringLiteral("out"));
    if (eaf.isEmpty() || out.isEmpty())
        throw cli::UsageError(Text::tr("export needs --eaf FILE and --out FILE (.tsv, .txt or .csv)"));
    refuseOutputOntoInputs(out, {eaf});
    QStringList notes;
    const AnnotationSet set = readEaf(eaf, &notes);
    printNotes(eaf, notes);
    TabExportOptions options;
    options.separator = out.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive) ? QLatin1Char(',') : QLatin1Char('\t');
    options.frameRate = cli::numberOption(parser, QStringLiteral("rate"), cli::kRateRange, 30.0);
    if (parser.isSet(QStringLiteral("tiers")))
        options.tiers = parser.value(QStringLiteral("tiers")).split(QLatin1Char(','), Qt::SkipEmptyParts);
    QByteArray bytes;
    try {
        bytes = exportDelimited(set, options);
    } catch (const std::invalid_argument &e) {
        throw FileError(eaf, QString::fromUtf8(e.what()));
    }
    writeFileAtomically(out, bytes);
    cli::printLine(Text::tr("wrote %1").arg(out));
    return cli::kExitOk;
}

int runInfo(const QCommandLineParser &parser)
{
    const QString eaf = parser.value(QStringLiteral("eaf"));
    if (eaf.isEmpty())
        throw cli::UsageError(Text::tr("info needs --eaf FILE"));
    QStringList notes;
    const AnnotationSet set = readEaf(eaf, &notes);
    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray tiers;
        for (const Tier &t : set.tiers)
            tiers.append(QJsonObject{{QStringLiteral("name"), t.name},
                                     {QStringLiteral("kind"), tierKindId(t.kind)},
                                     {QStringLiteral("annotations"), t.size()},
                                     {QStringLiteral("vocabulary"), t.vocabulary},
                                     {QStringLiteral("labels"), QJsonArray::fromStringList(t.labels())}});
        cli::printJson(QJsonDocument(QJsonObject{{QStringLiteral("file"), eaf},
                                                 {QStringLiteral("tiers"), tiers},
                                                 {QStringLiteral("notes"), QJsonArray::fromStringList(notes)}}));
        return cli::kExitOk;
    }
    printNotes(eaf, notes);
    for (const MediaDescriptor &m : set.media)
        cli::printLine(Text::tr("media %1 (%2), offset %3 s").arg(m.url, m.mimeType).arg(m.timeOrigin));
    for (const Tier &t : set.tiers)
        cli::printLine(Text::tr("tier %1 [%2]%3: %4 annotations, %5 labels")
                           .arg(t.name, tierKindId(t.kind),
                                t.vocabulary.isEmpty() ? QString() : Text::tr(", vocabulary %1").arg(t.vocabulary))
                           .arg(t.size())
                           .arg(t.labels().size()));
    return cli::kExitOk;
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("action"), Text::tr("auto, export or info"));
    parser.addOptions({
        {QStringLiteral("out"), Text::tr("auto: the .eaf to write; export: the .tsv/.txt (tab) or .csv to write."), QStringLiteral("FILE")},
        {QStringLiteral("openface"), Text::tr("auto: OpenFace CSV for AU presence events and tracking loss."), QStringLiteral("FILE")},
        {QStringLiteral("min-duration"), Text::tr("auto: shortest AU event kept, seconds (default 0.1)."), QStringLiteral("S")},
        {QStringLiteral("tracking"), Text::tr("auto: any track file whose invalid samples become a tier."), QStringLiteral("FILE")},
        {QStringLiteral("prediction"), Text::tr("auto: a predicted blend-shape track ..."), QStringLiteral("FILE")},
        {QStringLiteral("ground-truth"), Text::tr("... and its ground truth: marks where the error is large."), QStringLiteral("FILE")},
        {QStringLiteral("threshold"), Text::tr("auto: per-frame mean absolute error above which to mark (default 0.1)."), QStringLiteral("X")},
        {QStringLiteral("media"), Text::tr("auto: the video the tiers belong to (written as the media descriptor)."), QStringLiteral("FILE")},
        {QStringLiteral("eaf"), Text::tr("export, info: the ELAN file to read."), QStringLiteral("FILE")},
        {QStringLiteral("rate"), Text::tr("export: frames per second of the frame columns (default 30)."), QStringLiteral("HZ")},
        {QStringLiteral("tiers"), Text::tr("export: the tiers to export, comma-separated (default all)."), QStringLiteral("LIST")},
        {QStringLiteral("json"), Text::tr("info: print a JSON object.")},
    });
    cli::parseOrExit(parser, QStringLiteral("annotate"),
                     Text::tr("Annotation files. 'auto' writes automatic tiers (OpenFace AU events, tracking loss, large "
                        "prediction errors) to an ELAN .eaf for a coder to correct; 'export' writes an .eaf's tiers "
                        "as ELAN-style tab-delimited text with times in seconds and frames; 'info' lists an .eaf's "
                        "tiers. See docs/annotation.md."),
                     args);
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1)
        throw cli::UsageError(Text::tr("give one action: auto, export or info"));
    const QString action = positional.first();
    if (action == QLatin1String("auto"))
        return runAuto(parser);
    if (action == QLatin1String("export"))
        return runExport(parser);
    if (action == QLatin1String("info"))
        return runInfo(parser);
    throw cli::UsageError(Text::tr("unknown action '%1' (auto, export or info)").arg(action));
}

const aubs::cli::CommandRegistration reg("annotate", QT_TRANSLATE_NOOP("aubs::cli::Commands", "automatic annotation tiers to .eaf, .eaf to ELAN-style TSV/CSV, .eaf summary"), &run);

}  // namespace
