// aubs metrics: the paper's metrics of predictions against ground truth, per recording and averaged.

#include "cli_support.h"
#include "metrics_options.h"

#include <QJsonDocument>

namespace aubs::cli {
namespace {

int run(const QStringList &args)
{
    QCommandLineParser parser;
    addMetricsOptions(parser);
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print the result as JSON on stdout.")});
    parser.addOption({QStringLiteral("out"),
                      QStringLiteral("Also write the result to FILE (.json: everything; otherwise CSV, one row per recording)."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("per-shape"), QStringLiteral("Include per-blend-shape scores in JSON output.")});
    addBatchOptions(parser);
    parseOrExit(parser, QStringLiteral("metrics"),
                QStringLiteral("Computes RMSE (the paper's sqrt(MSE + 1e-7)), MAE, pooled R2, cosine similarity and\n"
                               "activation precision/recall of each prediction against its ground truth, paired by\n"
                               "recording key (<key>.csv with _pred_<key>.csv), and their mean over recordings as the\n"
                               "paper averages them (each recording counts once). PATH is a file or a folder;\n"
                               "--pred NAME=PATH adds further prediction sets side by side. Modes: paper (frames by\n"
                               "index, truncated to the shorter) or time (prediction interpolated at ground-truth times).\n"
                               "Example: aubs metrics --gt whole_test_dataset --pred GRU=GRUNetPack_RMSELoss_whole --json"),
                args);
    const metrics::MetricsRun out = runMetricsFromOptions(parser, metricsRequest(parser));
    reportProblems(out.result);
    const bool shapes = parser.isSet(QStringLiteral("per-shape"));
    if (parser.isSet(QStringLiteral("out")))
        metrics::writeResultFile(parser.value(QStringLiteral("out")), out.result, out.summaries, shapes);
    if (parser.isSet(QStringLiteral("json")))
        printJson(QJsonDocument(metrics::toJson(out.result, out.summaries, shapes)));
    else
        printText(metrics::formatTable(out.result, out.summaries));
    return out.result.failures.empty() ? kExitOk : kExitBadInput;
}

CommandRegistration reg("metrics", QT_TRANSLATE_NOOP("aubs::cli::Commands", "the paper's metrics (RMSE, R2, precision, recall) of predictions vs ground truth"), &run);

}  // namespace
}  // namespace aubs::cli
