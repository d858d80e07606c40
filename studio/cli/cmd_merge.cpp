// aubs merge: combines the outputs of `aubs metrics --shard K/N` runs into the result of one run.

#include "cli_support.h"

#include "core/metrics/metrics_result.h"
#include "core/train/sweep_table.h"

#include <QJsonDocument>
#include <cstdio>

namespace aubs::cli {
namespace {

int run(const QStringList &args)
{
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("files"), QStringLiteral("Shard outputs (JSON or CSV) of aubs metrics."),
                                 QStringLiteral("FILE..."));
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print the merged result as JSON on stdout.")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("Write the merged result to FILE (.json or .csv)."), QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("per-shape"), QStringLiteral("Keep per-blend-shape scores in JSON output.")});
    parseOrExit(parser, QStringLiteral("merge"),
                QStringLiteral("Merges shard outputs of `aubs metrics --shard K/N --out part-K.json` (or .csv) into\n"
                               "the result one unsharded run gives: recordings in key order, means and bootstrap\n"
                               "intervals recomputed over all of them. Shards must share every option.\n"
                               "CSV inputs carry no settings; the bootstrap then uses its defaults (2000, seed 42).\n"
                               "Example: aubs merge part-1.json part-2.json --out all.json\n"
                               "Models of `aubs train --sweep` (.aubsmodel) are printed in the layout of the paper's Table 1."),
                args);
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty())
        throw UsageError(QStringLiteral("give the shard outputs to merge"));
    if (std::all_of(files.begin(), files.end(), [](const QString &f) { return f.endsWith(QLatin1String(".aubsmodel")); })) {
        std::fputs(train::sweepTableText(files).toUtf8().constData(), stdout);
        return kExitOk;
    }
    std::vector<metrics::MetricsResult> parts;
    for (const QString &f : files)
        parts.push_back(metrics::readResultFile(f));
    // CSV carries no settings: adopt the JSON inputs' settings so mixed inputs compare equal.
    QJsonObject settings;
    for (const auto &p : parts)
        if (!p.settings.isEmpty())
            settings = p.settings;
    for (auto &p : parts)
        if (p.settings.isEmpty())
            p.settings = settings;
    const metrics::MetricsResult merged = metrics::mergeResults(parts, files);
    const auto summaries = metrics::summariseBySet(merged.recordings, metrics::bootstrapFromSettings(merged.settings));
    const bool shapes = parser.isSet(QStringLiteral("per-shape"));
    if (parser.isSet(QStringLiteral("out")))
        metrics::writeResultFile(parser.value(QStringLiteral("out")), merged, summaries, shapes);
    if (parser.isSet(QStringLiteral("json")))
        printJson(QJsonDocument(metrics::toJson(merged, summaries, shapes)));
    else
        std::fputs(metrics::formatTable(merged, summaries).toUtf8().constData(), stdout);
    return kExitOk;
}

CommandRegistration reg("merge", QT_TRANSLATE_NOOP("aubs::cli::Commands", "combine shard outputs of `aubs metrics --shard` into one result"), &run);

}  // namespace
}  // namespace aubs::cli
