#pragma once
// The options `aubs metrics` and `aubs report` share: which files (--gt, --pred [NAME=]PATH,
// key patterns), how to compare (--mode, --threshold, --time-range, --interval, --offset,
// --keep-invalid) and the bootstrap; and the stderr report of what could not be paired.

#include "core/metrics/metrics_run.h"

#include <QCommandLineParser>

namespace aubs::cli {

// The most resamples --bootstrap may ask for: each costs a pass over the recordings and keeps
// its means (8 metrics x 8 bytes), so 100,000 stay within a few MB and minutes.
constexpr int kMaxBootstrapResamples = 100000;

void addMetricsOptions(QCommandLineParser &parser);
// Every path the options read (--gt, --pred, --annotations), for refuseOutputOntoInputs.
QStringList metricsInputs(const QCommandLineParser &parser);
// Throws UsageError for missing or malformed options, FileError when --out is one of the inputs.
metrics::MetricsRequest metricsRequest(const QCommandLineParser &parser);
// Runs the request with --jobs, --shard and progress on stderr.
metrics::MetricsRun runMetricsFromOptions(const QCommandLineParser &parser, const metrics::MetricsRequest &request);
// Unpaired files, unmatched names, duplicate keys and per-file errors, on stderr.
void reportProblems(const metrics::MetricsResult &result);

}  // namespace aubs::cli
