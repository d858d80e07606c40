// aubs lag: the lag between an OpenFace AU track and an ARKit blend-shape track, for one pair or
// a whole data set (the paper's lag table), and the paper's corrected pairs for training.

#include "cli_support.h"

#include "core/align/lag_table.h"
#include "core/align/paper_correction.h"
#include "core/io/atomic_write.h"
#include "core/io/format.h"
#include "core/model/name_normaliser.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <cmath>

namespace {

using namespace aubs;
using namespace aubs::align;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::lag)
};

// "AU26_r:jawOpen,AU45:EyeBlinkLeft" -> canonical pairs.
std::vector<ChannelPair> parseChannels(const QString &text)
{
    std::vector<ChannelPair> pairs;
    for (const QString &item : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QStringList sides = item.split(QLatin1Char(':'));
        const auto au = sides.size() == 2 ? names::actionUnit(sides[0].trimmed()) : std::nullopt;
        const auto bs = sides.size() == 2 ? names::blendShape(sides[1].trimmed()) : std::nullopt;
        if (!au || !bs)
            throw cli::UsageError(Text::tr("--channels expects AU:blendShape pairs separated by commas "
                                     "(e.g. AU26_r:jawOpen,AU45_r:eyeBlinkLeft), got '%1'").arg(item));
        pairs.push_back({*au, *bs});
    }
    if (pairs.empty())
        throw cli::UsageError(Text::tr("--channels names no pair"));
    return pairs;
}

LagOptions lagOptions(const QCommandLineParser &parser)
{
    const QString method = parser.value(QStringLiteral("method"));
    std::optional<LagOptions> o = presetByName(method);
    if (!o)
        throw cli::UsageError(Text::tr("unknown --method '%1' (one of: %2)").arg(method, presetNames().join(QStringLiteral(", "))));
    if (parser.isSet(QStringLiteral("channels")))
        o->pairs = parseChannels(parser.value(QStringLiteral("channels")));
    o->maxLagSeconds = cli::numberOption(parser, QStringLiteral("max-lag-s"), {0, 3600, true}, o->maxLagSeconds);
    o->resampleRateHz = cli::numberOption(parser, QStringLiteral("resample-hz"), cli::kRateRange, o->resampleRateHz);
    o->minOverlap = cli::numberOption(parser, QStringLiteral("min-overlap"), {0, 1, true}, o->minOverlap);
    if (parser.isSet(QStringLiteral("subframe")))
        o->subSample = true;
    return *o;
}

KeyPattern patternOption(const QCommandLineParser &parser, const QString &name, KeyPattern fallback)
{
    if (!parser.isSet(name))
        return fallback;
    try {
        return KeyPattern(parser.value(name));
    } catch (const std::invalid_argument &e) {
        throw cli::UsageError(QStringLiteral("--%1: %2").arg(name, QString::fromUtf8(e.what())));
    }
}

QJsonValue finite(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue();  // JSON has no infinity: null
}

int runSingle(const QCommandLineParser &parser, const LagOptions &options)
{
    const QString ofPath = parser.value(QStringLiteral("openface")), arPath = parser.value(QStringLiteral("arkit"));
    if (parser.isSet(QStringLiteral("out")))
        throw cli::UsageError(Text::tr("--out writes the batch lag table; one pair prints its lag (--json for JSON)"));
    QString alignedName;
    if (parser.isSet(QStringLiteral("export-aligned"))) {
        const auto key = KeyPattern::paper().match(ofPath);
        alignedName = key ? pairingKey(*key) : QFileInfo(ofPath).completeBaseName();
        const QString dir = parser.value(QStringLiteral("export-aligned"));
        for (const QString &output : paperPairFiles(dir, alignedName))
            refuseOutputOntoInputs(output, {ofPath, arPath});
    }
    const Track openFace = readTrack(ofPath);
    const Track arkit = readTrack(arPath);
    const LagEstimate e = estimateLag(openFace, arkit, options);
    const bool outlier = std::abs(openFace.sampleCount() - arkit.sampleCount()) > kOutlierFrameDifference;
    if (parser.isSet(QStringLiteral("export-aligned")))
        writePaperPair(parser.value(QStringLiteral("export-aligned")), alignedName, paperCorrection(openFace, arkit, e.maxLag));
    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray channels;
        for (const ChannelPair &p : options.pairs)
            channels.append(QJsonArray{p.reference, p.target});
        cli::printJson(QJsonDocument(QJsonObject{
            {QStringLiteral("method"), e.method},
            {QStringLiteral("channels"), channels},
            {QStringLiteral("max_lag"), e.maxLag},
            {QStringLiteral("lag_samples"), e.lagSamples},
            {QStringLiteral("lag_rate_hz"), e.lagRateHz},
            {QStringLiteral("delay_s"), e.delaySeconds},
            {QStringLiteral("offset_s"), e.offsetSeconds},
            {QStringLiteral("max_corr"), e.maxCorr},
            {QStringLiteral("peak_ncc"), finite(e.peakNcc)},
            {QStringLiteral("peak_ratio"), finite(e.peakRatio)},
            {QStringLiteral("n_frames_openface"), e.referenceSamples},
            {QStringLiteral("n_frames_arkit"), e.targetSamples},
            {QStringLiteral("rate_openface_hz"), e.referenceRateHz},
            {QStringLiteral("rate_arkit_hz"), e.targetRateHz},
            {QStringLiteral("outlier"), outlier},
            {QStringLiteral("openface"), ofPath},
            {QStringLiteral("arkit"), arPath}}));
        return cli::kExitOk;
    }
    cli::printLine(Text::tr("method      %1").arg(e.method));
    cli::printLine(Text::tr("max_lag     %1 samples at %2 Hz%3")
                       .arg(e.maxLag)
                       .arg(e.lagRateHz, 0, 'f', 3)
                       .arg(e.lagSamples != e.maxLag ? Text::tr(" (refined %1)").arg(e.lagSamples, 0, 'f', 3) : QString()));
    cli::printLine(Text::tr("delay_s     %1").arg(e.delaySeconds, 0, 'f', 6));
    cli::printLine(Text::tr("offset_s    %1  (ARKit track offset on the recording clock)").arg(e.offsetSeconds, 0, 'f', 6));
    cli::printLine(Text::tr("max_corr    %1").arg(e.maxCorr, 0, 'g', 10));
    cli::printLine(Text::tr("confidence  peak NCC %1, peak ratio %2").arg(e.peakNcc, 0, 'f', 3).arg(e.peakRatio, 0, 'f', 2));
    cli::printLine(Text::tr("openface    %1 frames, %2 fps  %3").arg(e.referenceSamples).arg(e.referenceRateHz, 0, 'f', 3).arg(ofPath));
    cli::printLine(Text::tr("arkit       %1 frames, %2 fps  %3%4")
                       .arg(e.targetSamples)
                       .arg(e.targetRateHz, 0, 'f', 3)
                       .arg(arPath, outlier ? Text::tr("  (outlier: frame counts differ by more than 60)") : QString()));
    return cli::kExitOk;
}

int runBatch(const QCommandLineParser &parser, const LagOptions &options)
{
    if (!parser.isSet(QStringLiteral("out")))
        throw cli::UsageError(Text::tr("--openface-dir and --arkit-dir need --out FILE for the lag table"));
    const QStringList inputDirs{parser.value(QStringLiteral("openface-dir")), parser.value(QStringLiteral("arkit-dir"))};
    refuseOutputOntoInputs(parser.value(QStringLiteral("out")), inputDirs);
    if (parser.isSet(QStringLiteral("export-aligned")))
        refuseOutputFolderOntoInputs(parser.value(QStringLiteral("export-aligned")), inputDirs);
    const KeyPattern ofPattern = patternOption(parser, QStringLiteral("key-pattern"), KeyPattern::paper());
    const KeyPattern arPattern = patternOption(parser, QStringLiteral("arkit-key-pattern"),
                                               parser.isSet(QStringLiteral("key-pattern")) ? ofPattern : paperArkitKeyPattern());
    const Pairing pairing = pairLagFiles(parser.value(QStringLiteral("openface-dir")), parser.value(QStringLiteral("arkit-dir")),
                                         ofPattern, arPattern);
    for (const QString &p : pairing.unpairedOpenFace)
        cli::printError(Text::tr("unpaired OpenFace file (no ARKit file with its key): %1").arg(p));
    for (const QString &p : pairing.unpairedArkit)
        cli::printError(Text::tr("unpaired ARKit file (no OpenFace file with its key): %1").arg(p));
    for (const QString &p : pairing.duplicates)
        cli::printError(Text::tr("duplicate key, file ignored: %1").arg(p));
    if (!pairing.ignored.isEmpty())
        cli::printError(Text::tr("%1 .csv files match neither key pattern (first: %2)").arg(pairing.ignored.size()).arg(pairing.ignored.first()));

    const cli::Shard shard = cli::shardOption(parser);
    std::vector<LagPairFiles> mine;
    for (qsizetype i = 0; i < qsizetype(pairing.pairs.size()); ++i)
        if (shard.contains(i))
            mine.push_back(pairing.pairs[size_t(i)]);
    if (mine.empty())
        throw cli::UsageError(Text::tr("no OpenFace/ARKit pair found (shard %1/%2 of %3 pairs)")
                                  .arg(shard.index).arg(shard.count).arg(pairing.pairs.size()));

    LagBatchOptions batch;
    batch.lag = options;
    batch.jobs = cli::jobsOption(parser);
    batch.exportAlignedDir = parser.value(QStringLiteral("export-aligned"));
    const std::vector<LagRow> rows = computeLagTable(mine, batch, [](qsizetype done, qsizetype total, const QString &key) {
        cli::reportProgress(done, total, key);
    });
    int failed = 0, outliers = 0;
    for (const LagRow &r : rows) {
        if (!r.error.isEmpty()) {
            cli::printError(r.error);
            ++failed;
        }
        outliers += r.outlier ? 1 : 0;
    }
    writeLagTable(parser.value(QStringLiteral("out")), rows, parser.isSet(QStringLiteral("confidence")));
    cli::printError(Text::tr("%1 pairs measured, %2 outliers, %3 failed, %4 unpaired; table: %5")
                        .arg(int(rows.size()) - failed)
                        .arg(outliers)
                        .arg(failed)
                        .arg(pairing.unpairedOpenFace.size() + pairing.unpairedArkit.size())
                        .arg(parser.value(QStringLiteral("out"))));
    return failed ? cli::kExitBadInput : cli::kExitOk;
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addOptions({
        {QStringLiteral("openface"), Text::tr("OpenFace CSV (the reference track)."), QStringLiteral("FILE")},
        {QStringLiteral("arkit"), Text::tr("ARKit blend-shape file: Live Link Face or plain CSV (the track to shift)."), QStringLiteral("FILE")},
        {QStringLiteral("openface-dir"), Text::tr("Batch: folder of OpenFace CSVs, searched recursively."), QStringLiteral("DIR")},
        {QStringLiteral("arkit-dir"), Text::tr("Batch: folder of ARKit CSVs, searched recursively."), QStringLiteral("DIR")},
        {QStringLiteral("out"), Text::tr("Batch: the lag table to write (the paper's columns plus outlier)."), QStringLiteral("FILE")},
        {QStringLiteral("method"), Text::tr("paper (default), ncc or ncc-time; see docs/align.md."), QStringLiteral("NAME"), QStringLiteral("paper")},
        {QStringLiteral("channels"), Text::tr("Channel pairs scored together, AU:blendShape[,...] (default AU26_r:jawOpen)."), QStringLiteral("LIST")},
        {QStringLiteral("max-lag-s"), Text::tr("Search only lags up to this many seconds either way."), QStringLiteral("S")},
        {QStringLiteral("min-overlap"), Text::tr("Shortest overlap a lag may leave, fraction of the shorter track."), QStringLiteral("F")},
        {QStringLiteral("resample-hz"), Text::tr("ncc-time: the common time base (default: the higher frame rate)."), QStringLiteral("HZ")},
        {QStringLiteral("subframe"), Text::tr("Refine the peak to a fraction of a frame (parabola; on in ncc, ncc-time).")},
        {QStringLiteral("key-pattern"), Text::tr("Regular expression with named groups participant, volume, script (or key) "
                                            "pairing the files (default: the paper's naming)."), QStringLiteral("REGEX")},
        {QStringLiteral("arkit-key-pattern"), Text::tr("The ARKit side's pattern when it differs from --key-pattern."), QStringLiteral("REGEX")},
        {QStringLiteral("export-aligned"), Text::tr("Also write the paper's corrected pairs (ground_truth/ and au/ CSVs; outliers skipped)."), QStringLiteral("DIR")},
        {QStringLiteral("confidence"), Text::tr("Batch: add offset_s, peak_ncc and peak_ratio columns.")},
        {QStringLiteral("json"), Text::tr("Single pair: print a JSON object.")},
    });
    cli::addBatchOptions(parser);
    cli::parseOrExit(parser, QStringLiteral("lag"),
                     Text::tr("Measures the lag between an OpenFace AU track and an ARKit track by cross-correlation "
                        "(AU26_r/5 against jawOpen by default), as the paper does (--method paper) or with the "
                        "better methods beside it. One pair: --openface and --arkit. A data set: --openface-dir, "
                        "--arkit-dir and --out, pairing files by key."),
                     args);
    const LagOptions options = lagOptions(parser);
    const bool single = parser.isSet(QStringLiteral("openface")) || parser.isSet(QStringLiteral("arkit"));
    const bool batch = parser.isSet(QStringLiteral("openface-dir")) || parser.isSet(QStringLiteral("arkit-dir"));
    if (single == batch)
        throw cli::UsageError(Text::tr("give either --openface and --arkit, or --openface-dir, --arkit-dir and --out"));
    if (single && !(parser.isSet(QStringLiteral("openface")) && parser.isSet(QStringLiteral("arkit"))))
        throw cli::UsageError(Text::tr("--openface and --arkit go together"));
    if (batch && !(parser.isSet(QStringLiteral("openface-dir")) && parser.isSet(QStringLiteral("arkit-dir"))))
        throw cli::UsageError(Text::tr("--openface-dir and --arkit-dir go together"));
    return single ? runSingle(parser, options) : runBatch(parser, options);
}

const aubs::cli::CommandRegistration reg("lag", QT_TRANSLATE_NOOP("aubs::cli::Commands", "lag between OpenFace AUs and ARKit blend shapes (the paper's method and better ones)"), &run);

}  // namespace
