// aubs merge: combines the outputs of `aubs metrics --shard K/N` runs into the result of one run.

#include "cli_support.h"
#include "metrics_options.h"

#include "core/io/atomic_write.h"
#include "core/io/file_error.h"
#include "core/metrics/metrics_result.h"

#include <QJsonDocument>
#include <QMap>

namespace aubs::cli {
namespace {

// JSON shard outputs name their shard (K of N): every one of 1..N must be given, once; a CSV
// input names none and may be any of the missing ones. The shard numbers are then dropped, so
// that the shards' settings compare equal.
void checkShardsComplete(std::vector<metrics::MetricsResult> &parts, const QStringList &files)
{
    int count = 0, unnamed = 0;
    QMap<int, QString> given;
    for (size_t i = 0; i < parts.size(); ++i) {
        const QJsonObject shard = parts[i].settings.value(QStringLiteral("shard")).toObject();
        parts[i].settings.remove(QStringLiteral("shard"));
        if (shard.isEmpty()) {
            ++unnamed;
            continue;
        }
        const int k = shard.value(QStringLiteral("index")).toInt(), n = shard.value(QStringLiteral("count")).toInt();
        if (n < 1 || k < 1 || k > n)
            throw FileError(files[int(i)], QStringLiteral("settings.shard: expected index K and count N with 1 <= K <= N"));
        if (count != 0 && n != count)
            throw FileError(files[int(i)], QStringLiteral("is shard %1 of %2, but %3 is of %4").arg(k).arg(n).arg(given.first()).arg(count));
        if (given.contains(k))
            throw FileError(files[int(i)], QStringLiteral("is shard %1/%2, as is %3").arg(k).arg(n).arg(given.value(k)));
        count = n;
        given.insert(k, files[int(i)]);
    }
    QStringList missing;
    for (int k = 1; k <= count; ++k)
        if (!given.contains(k))
            missing << QStringLiteral("%1/%2").arg(k).arg(count);
    if (missing.size() > unnamed)
        throw UsageError(QStringLiteral("shard %1 missing: give the output of every `aubs metrics --shard K/%2` run")
                             .arg(missing.join(QStringLiteral(", ")))
                             .arg(count));
}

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
                               "Example: aubs merge part-1.json part-2.json --out all.json"),
                args);
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty())
        throw UsageError(QStringLiteral("give the shard outputs to merge"));
    refuseOutputOntoInputs(parser.value(QStringLiteral("out")), files);
    std::vector<metrics::MetricsResult> parts;
    for (const QString &f : files)
        parts.push_back(metrics::readResultFile(f));
    checkShardsComplete(parts, files);
    // CSV carries no settings: adopt the JSON inputs' settings so mixed inputs compare equal.
    QJsonObject settings;
    for (const auto &p : parts)
        if (!p.settings.isEmpty())
            settings = p.settings;
    for (auto &p : parts)
        if (p.settings.isEmpty())
            p.settings = settings;
    const metrics::MetricsResult merged = metrics::mergeResults(parts, files);
    const metrics::BootstrapOptions bootstrap = metrics::bootstrapFromSettings(merged.settings);
    if (bootstrap.resamples < 0 || bootstrap.resamples > kMaxBootstrapResamples || !(bootstrap.level > 0 && bootstrap.level < 1))
        throw FileError(files.first(), QStringLiteral("settings.bootstrap: expected resamples in [0, %1] and a level in (0, 1)")
                                           .arg(kMaxBootstrapResamples));
    const auto summaries = metrics::summariseBySet(merged.recordings, bootstrap);
    const bool shapes = parser.isSet(QStringLiteral("per-shape"));
    if (parser.isSet(QStringLiteral("out")))
        metrics::writeResultFile(parser.value(QStringLiteral("out")), merged, summaries, shapes);
    if (parser.isSet(QStringLiteral("json")))
        printJson(QJsonDocument(metrics::toJson(merged, summaries, shapes)));
    else
        printText(metrics::formatTable(merged, summaries));
    return kExitOk;
}

CommandRegistration reg("merge", QT_TRANSLATE_NOOP("aubs::cli::Commands", "combine shard outputs of `aubs metrics --shard` into one result"), &run);

}  // namespace
}  // namespace aubs::cli
