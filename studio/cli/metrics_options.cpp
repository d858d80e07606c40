#include "metrics_options.h"

#include "cli_support.h"
#include "core/annotation/recording_windows.h"

#include <QDir>
#include <QFileInfo>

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

Interval interval(const QString &text, const QString &option)
{
    const QStringList parts = text.split(QLatin1Char(':'));
    bool ok1 = false, ok2 = false;
    Interval iv;
    if (parts.size() == 2) {
        iv.start = parts[0].toDouble(&ok1);
        iv.end = parts[1].toDouble(&ok2);
    }
    if (!ok1 || !ok2 || iv.end < iv.start)
        throw UsageError(QStringLiteral("%1 expects START:END in seconds with START <= END, got '%2'").arg(option, text));
    return iv;
}

// "NAME=PATH" names a prediction set; a bare PATH is named after its file or folder.
PredictionSource predictionSource(const QString &value)
{
    const int eq = int(value.indexOf(QLatin1Char('=')));
    if (eq > 0 && !QFileInfo::exists(value) && !value.left(eq).contains(QLatin1Char('/')))
        return {value.left(eq), value.mid(eq + 1), {}};
    const QFileInfo info(value);
    return {info.isDir() ? QDir(value).dirName() : info.completeBaseName(), value, {}};
}

}  // namespace

void addMetricsOptions(QCommandLineParser &parser)
{
    parser.addOption({QStringLiteral("gt"), QStringLiteral("Ground-truth file or folder."), QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("pred"), QStringLiteral("Prediction file or folder, optionally named: NAME=PATH (repeatable)."),
                      QStringLiteral("[NAME=]PATH")});
    parser.addOption({QStringLiteral("mode"), QStringLiteral("paper (by index, truncated; default) or time (interpolated at ground-truth times)."),
                      QStringLiteral("MODE"), QStringLiteral("paper")});
    parser.addOption({QStringLiteral("threshold"),
                      QStringLiteral("Activation threshold: active when value > X (default 0: active when not exactly zero, as the paper)."),
                      QStringLiteral("X"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("time-range"), QStringLiteral("Only frames between START and END seconds (ground-truth clock)."),
                      QStringLiteral("START:END")});
    parser.addOption({QStringLiteral("interval"), QStringLiteral("Only frames inside these intervals (repeatable)."),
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
    parser.addOption({QStringLiteral("include"),
                      QStringLiteral("Only frames inside this tier's annotations, or some labels of it: TIER or TIER:LABEL1,LABEL2 (repeatable)."),
                      QStringLiteral("SELECTION")});
    parser.addOption({QStringLiteral("exclude"), QStringLiteral("Leave out frames inside these annotations, e.g. \"tracking lost\" (repeatable)."),
                      QStringLiteral("SELECTION")});
    parser.addOption({QStringLiteral("by-label"), QStringLiteral("Also score each label of this tier on its own."), QStringLiteral("TIER")});
}

MetricsRequest metricsRequest(const QCommandLineParser &parser)
{
    MetricsRequest r;
    if (!parser.isSet(QStringLiteral("gt")) || !parser.isSet(QStringLiteral("pred")))
        throw UsageError(QStringLiteral("--gt PATH and at least one --pred PATH are required"));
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
    bool ok = false;
    r.options.activation.threshold = parser.value(QStringLiteral("threshold")).toDouble(&ok);
    if (!ok || r.options.activation.threshold < 0)
        throw UsageError(QStringLiteral("--threshold expects a number >= 0, got '%1'").arg(parser.value(QStringLiteral("threshold"))));
    r.options.align.predictionOffset = parser.value(QStringLiteral("offset")).toDouble(&ok);
    if (!ok)
        throw UsageError(QStringLiteral("--offset expects seconds, got '%1'").arg(parser.value(QStringLiteral("offset"))));
    if (parser.isSet(QStringLiteral("time-range")))
        r.options.align.timeRange = interval(parser.value(QStringLiteral("time-range")), QStringLiteral("--time-range"));
    for (const QString &v : parser.values(QStringLiteral("interval")))
        r.options.align.intervals.push_back(interval(v, QStringLiteral("--interval")));
    r.options.align.skipInvalid = !parser.isSet(QStringLiteral("keep-invalid"));
    r.bootstrap.resamples = parser.value(QStringLiteral("bootstrap")).toInt(&ok);
    if (!ok || r.bootstrap.resamples < 0)
        throw UsageError(QStringLiteral("--bootstrap expects a whole number >= 0, got '%1'").arg(parser.value(QStringLiteral("bootstrap"))));
    r.bootstrap.seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        throw UsageError(QStringLiteral("--seed expects a whole number, got '%1'").arg(parser.value(QStringLiteral("seed"))));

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
    return runMetrics(request, control, shard.index, shard.count);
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
