#include "metrics_options.h"

#include "cli_support.h"
#include "core/annotation/recording_windows.h"
#include "core/io/atomic_write.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonObject>

namespace aubs::cli {

using namespace aubs::metrics;

namespace {

KeyPattern pattern(const QString &text, const QString &option)
{
    try {
        return KeyPattern(text);
    } catch (const std::invalid_argument &e) {
        throw UsageError(QStringLiteral("%1: %2").arg(option, QString::fromUtf8(e.what())));
    }
}

// START:END in seconds on the ground truth's clock, both finite, START <= END (both inclusive).
Interval interval(const QString &text, const QString &option)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() != 2)
        throw UsageError(QStringLiteral("%1 expects START:END in seconds, got '%2'").arg(option, text));
    const Range seconds{-1e7, 1e7};
    const Interval iv{number(parts[0], option + QStringLiteral(" START"), seconds),
                      number(parts[1], option + QStringLiteral(" END"), seconds)};
    if (iv.end < iv.start)
        throw UsageError(QStringLiteral("%1 expects START <= END, got '%2'").arg(option, text));
    return iv;
}

// "NAME=PATH" names a prediction set; a bare PATH is named after its file or folder.
PredictionSource predictionSource(const QString &value)
{
    const int eq = int(value.indexOf(QLatin1Char('=')));
    if (eq > 0 && !QFileInfo::exists(value) && !value.left(eq).contains(QLatin1Char('/'))) {
        if (eq + 1 == value.size())
            throw UsageError(QStringLiteral("--pred %1: the path after '=' is empty (give NAME=PATH)").arg(value));
        return {value.left(eq), value.mid(eq + 1), {}};
    }
    const QFileInfo info(value);
    return {info.isDir() ? QDir(value).dirName() : info.completeBaseName(), value, {}};
}

}  // namespace

void addMetricsOptions(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("gt"), QStringLiteral("Ground-truth file or folder."), QStringLiteral("PATH")});
    addRepeatableOption(parser, {QStringLiteral("pred"), QStringLiteral("Prediction file or folder, optionally named: NAME=PATH (repeatable)."),
                                 QStringLiteral("[NAME=]PATH")});
    parser.addOption({QStringLiteral("mode"), QStringLiteral("paper (by index, truncated; default) or time (interpolated at ground-truth times)."),
                      QStringLiteral("MODE"), QStringLiteral("paper")});
    parser.addOption({QStringLiteral("threshold"),
                      QStringLiteral("Activation threshold: active when value > X (default 0: active when not exactly zero, as the paper)."),
                      QStringLiteral("X"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("time-range"), QStringLiteral("Only frames between START and END seconds (ground-truth clock)."),
                      QStringLiteral("START:END")});
    addRepeatableOption(parser, {QStringLiteral("interval"), QStringLiteral("Only frames inside these intervals (repeatable)."),
                                 QStringLiteral("START:END")});
    parser.addOption({QStringLiteral("offset"), QStringLiteral("Seconds added to prediction times in time mode (a known lag)."),
                      QStringLiteral("SECONDS"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("keep-invalid"), QStringLiteral("Also score frames marked invalid (tracking lost).")});
    parser.addOption({QStringLiteral("gt-pattern"),
                      QStringLiteral("Regular expression for keys in ground-truth names (named groups key, participant, volume, script)."),
                      QStringLiteral("REGEX")});
    parser.addOption({QStringLiteral("pred-pattern"), QStringLiteral("The same for prediction names (default: --gt-pattern)."),
                      QStringLiteral("REGEX")});
    parser.addOption({QStringLiteral("bootstrap"), QStringLiteral("Bootstrap resamples for confidence intervals (0: none)."),
                      QStringLiteral("N"), QStringLiteral("2000")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Bootstrap seed."), QStringLiteral("S"), QStringLiteral("42")});
    parser.addOption({QStringLiteral("annotations"),
                      QStringLiteral("ELAN .eaf file, or a folder of <key>.eaf files, giving windows on the ground-truth clock."),
                      QStringLiteral("PATH")});
    addRepeatableOption(parser, {QStringLiteral("include"),
                      QStringLiteral("Only frames inside this tier's annotations, or some labels of it: TIER or TIER:LABEL1,LABEL2 (repeatable)."),
                      QStringLiteral("SELECTION")});
    addRepeatableOption(parser, {QStringLiteral("exclude"), QStringLiteral("Leave out frames inside these annotations, e.g. \"tracking lost\" (repeatable)."),
                      QStringLiteral("SELECTION")});
    parser.addOption({QStringLiteral("by-label"), QStringLiteral("Also score each label of this tier on its own."), QStringLiteral("TIER")});
}

QStringList metricsInputs(const QCommandLineParser &parser)
{
    QStringList inputs{parser.value(QStringLiteral("gt")), parser.value(QStringLiteral("annotations"))};
    for (const QString &v : parser.values(QStringLiteral("pred")))
        inputs << predictionSource(v).path;
    return inputs;
}

MetricsRequest metricsRequest(const QCommandLineParser &parser)
{
    MetricsRequest r;
    if (!parser.isSet(QStringLiteral("gt")) || !parser.isSet(QStringLiteral("pred")))
        throw UsageError(QStringLiteral("--gt PATH and at least one --pred PATH are required"));
    refuseOutputOntoInputs(parser.value(QStringLiteral("out")), metricsInputs(parser));
    r.pairing.groundTruthPath = parser.value(QStringLiteral("gt"));
    if (parser.isSet(QStringLiteral("gt-pattern")))
        r.pairing.groundTruthPattern = pattern(parser.value(QStringLiteral("gt-pattern")), QStringLiteral("--gt-pattern"));
    std::optional<KeyPattern> predPattern;
    if (parser.isSet(QStringLiteral("pred-pattern")))
        predPattern = pattern(parser.value(QStringLiteral("pred-pattern")), QStringLiteral("--pred-pattern"));
    QStringList names;
    for (const QString &v : parser.values(QStringLiteral("pred"))) {
        PredictionSource s = predictionSource(v);
        s.pattern = predPattern;
        if (names.contains(s.name))
            throw UsageError(QStringLiteral("two prediction sets are named '%1'; name them with --pred NAME=PATH").arg(s.name));
        names << s.name;
        r.pairing.predictions.push_back(s);
    }
    const auto mode = modeFromName(parser.value(QStringLiteral("mode")));
    if (!mode)
        throw UsageError(QStringLiteral("--mode expects paper or time, got '%1'").arg(parser.value(QStringLiteral("mode"))));
    r.options.align.mode = *mode;
    r.options.activation.threshold = numberOption(parser, QStringLiteral("threshold"), {0, 1000}, 0);
    r.options.align.predictionOffset = numberOption(parser, QStringLiteral("offset"), {-3600, 3600}, 0);
    if (parser.isSet(QStringLiteral("time-range")))
        r.options.align.timeRange = interval(parser.value(QStringLiteral("time-range")), QStringLiteral("--time-range"));
    for (const QString &v : parser.values(QStringLiteral("interval")))
        r.options.align.intervals.push_back(interval(v, QStringLiteral("--interval")));
    r.options.align.skipInvalid = !parser.isSet(QStringLiteral("keep-invalid"));
    r.bootstrap.resamples = int(wholeNumberOption(parser, QStringLiteral("bootstrap"), 0, kMaxBootstrapResamples, 2000));
    bool ok = false;
    r.bootstrap.seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        throw UsageError(QStringLiteral("--seed: expected a whole number in [0, 18446744073709551615], got %1").arg(parser.value(QStringLiteral("seed"))));

    annotation::WindowRequest windows;
    windows.pattern = r.pairing.groundTruthPattern;
    for (const QString &v : parser.values(QStringLiteral("include")))
        windows.include.push_back(annotation::parseSelection(v));
    for (const QString &v : parser.values(QStringLiteral("exclude")))
        windows.exclude.push_back(annotation::parseSelection(v));
    windows.byLabelTier = parser.value(QStringLiteral("by-label"));
    if (parser.isSet(QStringLiteral("annotations"))) {
        if (windows.restricts() && parser.isSet(QStringLiteral("interval")))
            throw UsageError(QStringLiteral("--include/--exclude cannot be combined with --interval (use one kind of window)"));
        windows.annotationsPath = parser.value(QStringLiteral("annotations"));
        r.attachWindows = annotation::annotationWindows(windows);
    } else if (windows.restricts() || !windows.byLabelTier.isEmpty()) {
        throw UsageError(QStringLiteral("--include, --exclude and --by-label need --annotations PATH"));
    }
    return r;
}

MetricsRun runMetricsFromOptions(const QCommandLineParser &parser, const MetricsRequest &request)
{
    const Shard shard = shardOption(parser);
    RunControl control;
    control.jobs = jobsOption(parser);
    control.progress = [](int done, int total, const QString &key) { reportProgress(done, total, key); };
    MetricsRun run = runMetrics(request, control, shard.index, shard.count);
    if (run.result.recordings.empty() && run.result.failures.empty()) {
        reportProblems(run.result);
        throw UsageError(QStringLiteral("no ground-truth/prediction pair found%1")
                             .arg(shard.count > 1 ? QStringLiteral(" in shard %1/%2").arg(shard.index).arg(shard.count) : QString()));
    }
    if (shard.count > 1)  // so that `aubs merge` can tell a missing shard
        run.result.settings.insert(QStringLiteral("shard"), QJsonObject{{QStringLiteral("index"), shard.index},
                                                                        {QStringLiteral("count"), shard.count}});
    return run;
}

void reportProblems(const MetricsResult &r)
{
    auto list = [](const QString &what, const QStringList &files) {
        if (files.isEmpty())
            return;
        printError(QStringLiteral("%1 (%2):").arg(what).arg(files.size()));
        for (const QString &f : files)
            printError(QStringLiteral("  ") + f);
    };
    list(QStringLiteral("ground truth without prediction"), r.unpairedGroundTruth);
    for (int i = 0; i < r.predictionSets.size() && size_t(i) < r.unpairedPredictions.size(); ++i)
        list(QStringLiteral("%1: predictions without ground truth").arg(r.predictionSets[i]), r.unpairedPredictions[size_t(i)]);
    list(QStringLiteral("file names the key pattern does not match"), r.unmatchedNames);
    list(QStringLiteral("keys found twice"), r.duplicateKeys);
    for (const FileFailure &f : r.failures)
        printError(f.message);
}

}  // namespace aubs::cli
