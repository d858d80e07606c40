// aubs train: trains the paper's GRUNetPack on corrected pairs (or OpenFace + ARKit folders) as
// core/train/model_training.h does, one progress line per epoch, the test metrics at the end;
// --sweep runs several configurations (Table 1's rows: resources/train/table1_sweep.json), one
// shard of them with --shard K/N. Ctrl+C stops after abandoning the current epoch; --resume
// continues from the last finished one to the same weights.

#include "cli_support.h"

#include "core/io/file_error.h"
#include "core/train/json_file.h"
#include "core/train/model_training.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <csignal>
#include <cstdio>

namespace {

using namespace aubs;
using namespace aubs::train;

// The translation context of this file's messages (lupdate reads it from the macro).
struct Text {
    Q_DECLARE_TR_FUNCTIONS(aubs::cli::train)
};

std::atomic_bool g_cancel{false};

extern "C" void onInterrupt(int)
{
    g_cancel = true;  // a lock-free atomic store: safe in a signal handler
}

void addOptions(QCommandLineParser &p)
{
    auto add = [&](const char *name, const QString &help, const char *value = nullptr, const char *def = nullptr) {
        if (value)
            p.addOption({QLatin1String(name), help, QLatin1String(value), def ? QLatin1String(def) : QString()});
        else
            p.addOption({QLatin1String(name), help});
    };
    add("pairs", Text::tr("Corrected pairs as `aubs lag --export-aligned DIR` writes them (DIR/au, DIR/ground_truth)."), "DIR");
    add("openface-dir", Text::tr("OpenFace CSVs (the paper's names), paired with --arkit-dir, lag-corrected on the way."), "DIR");
    add("arkit-dir", Text::tr("ARKit captures (the paper's names)."), "DIR");
    add("split", Text::tr("paper (random_split of the sorted keys, PyTorch's exactly), participant (no speaker in two parts) "
                    "or a JSON file {\"train\": [...], \"validation\": [...], \"test\": [...]} (aubs split --json)."),
        "paper|participant|FILE", "paper");
    add("split-seed", Text::tr("Seed of the split (default 42, the paper's)."), "S", "42");
    add("fractions", Text::tr("Train, validation and test fractions (default 0.7,0.1,0.2)."), "F,F,F", "0.7,0.1,0.2");
    add("hidden", Text::tr("GRU hidden size (default 256)."), "H", "256");
    add("batch", Text::tr("Sequences per batch (default 8)."), "N", "8");
    add("loss", Text::tr("rmse (sqrt(MSE + 1e-7), the default), mse or l1, per sequence, summed over the batch."), "LOSS", "rmse");
    add("lr", Text::tr("Adam's learning rate (default 1e-3)."), "LR", "1e-3");
    add("weight-decay", Text::tr("Adam's L2 weight decay (default 0)."), "W", "0");
    add("scheduler", Text::tr("none, step (StepLR), multistep (MultiStepLR) or cosine (CosineAnnealingLR)."), "KIND", "none");
    add("step-size", Text::tr("StepLR's step_size in epochs (default 30)."), "N", "30");
    add("milestones", Text::tr("MultiStepLR's milestones (default 30,60,90)."), "E,E,...", "30,60,90");
    add("gamma", Text::tr("StepLR / MultiStepLR factor (default 0.1)."), "G", "0.1");
    add("t-max", Text::tr("CosineAnnealingLR's T_max in epochs (default 100)."), "N", "100");
    add("patience", Text::tr("Epochs without a lower validation loss before stopping (default 10)."), "N", "10");
    add("epochs", Text::tr("At most this many epochs (default 100)."), "N", "100");
    add("dropout", Text::tr("Dropout of the linear layer's outputs while training (default 0.1)."), "P", "0.1");
    add("init", Text::tr("Start from this GRUNetPack checkpoint instead of N(0, 0.01)."), "FILE.pth");
    add("shuffle", Text::tr("paper (a new random batch order every epoch) or none (the split's order)."), "paper|none", "paper");
    add("seed", Text::tr("Seed of the initial weights, batch order and dropout (default 42)."), "S", "42");
    add("threads", Text::tr("Training threads (default 1; the same seed and threads give the same weights)."), "N", "1");
    add("keep", Text::tr("best (the weights of the lowest validation loss, the default) or last (the paper's notebook)."), "best|last", "best");
    add("name", Text::tr("The model's name in the manifest and the studio."), "NAME");
    add("resume", Text::tr("Continue the interrupted run whose state is in DIR (NAME.training beside its --out)."), "DIR");
    add("sweep", Text::tr("Run every configuration of this JSON file (an object of option overrides per entry of \"configs\"); "
                    "--out is then a folder and each configuration writes <name>.pth there."), "CONFIGS.json");
    add("out", Text::tr("The model to write: MODEL.pth, with MODEL.aubsmodel, MODEL.test-metrics.json and "
                  "MODEL.test-predictions/ beside it."), "MODEL.pth");
    add("json", Text::tr("Print each configuration's outcome as JSON at the end."));
    cli::addBatchOptions(p);
}

int intOption(const QCommandLineParser &p, const char *name, int min)
{
    bool ok = false;
    const int v = p.value(QLatin1String(name)).toInt(&ok);
    if (!ok || v < min)
        throw cli::UsageError(Text::tr("--%1 expects a whole number of at least %2, got '%3'").arg(QLatin1String(name)).arg(min).arg(p.value(QLatin1String(name))));
    return v;
}

double doubleOption(const QCommandLineParser &p, const char *name, double min, double below)
{
    bool ok = false;
    const double v = p.value(QLatin1String(name)).toDouble(&ok);
    if (!ok || !(v >= min && v < below))
        throw cli::UsageError(Text::tr("--%1 expects a number in [%2, %3), got '%4'").arg(QLatin1String(name)).arg(min).arg(below).arg(p.value(QLatin1String(name))));
    return v;
}

quint64 seedOption(const QCommandLineParser &p, const char *name)
{
    bool ok = false;
    const quint64 v = p.value(QLatin1String(name)).toULongLong(&ok);
    if (!ok)
        throw cli::UsageError(Text::tr("--%1 expects a non-negative integer, got '%2'").arg(QLatin1String(name), p.value(QLatin1String(name))));
    return v;
}

QString choice(const QCommandLineParser &p, const char *name, const QStringList &allowed)
{
    const QString v = p.value(QLatin1String(name));
    if (!allowed.contains(v))
        throw cli::UsageError(Text::tr("--%1 is one of %2, got '%3'").arg(QLatin1String(name), allowed.join(QStringLiteral(", ")), v));
    return v;
}

TrainingRequest requestFrom(const QCommandLineParser &p)
{
    TrainingRequest r;
    r.pairsDir = p.value(QStringLiteral("pairs"));
    r.openFaceDir = p.value(QStringLiteral("openface-dir"));
    r.arkitDir = p.value(QStringLiteral("arkit-dir"));
    if (r.pairsDir.isEmpty() == (r.openFaceDir.isEmpty() || r.arkitDir.isEmpty()))
        throw cli::UsageError(Text::tr("give either --pairs DIR or both --openface-dir and --arkit-dir"));
    r.splitSpec = p.value(QStringLiteral("split"));
    r.splitOptions.seed = seedOption(p, "split-seed");
    try {
        r.splitOptions.fractions = parseFractions(p.value(QStringLiteral("fractions")));
    } catch (const std::invalid_argument &e) {
        throw cli::UsageError(QStringLiteral("--fractions: ") + QString::fromUtf8(e.what()));
    }
    TrainingOptions &o = r.options;
    o.hidden = intOption(p, "hidden", 1);
    o.batchSize = intOption(p, "batch", 1);
    const QString loss = choice(p, "loss", {QStringLiteral("rmse"), QStringLiteral("mse"), QStringLiteral("l1")});
    o.loss = loss == QLatin1String("l1") ? Loss::L1 : loss == QLatin1String("mse") ? Loss::Mse : Loss::Rmse;
    o.adam.learningRate = cli::number(p.value(QStringLiteral("lr")), QStringLiteral("--lr"), {0, 10, true, false});
    o.adam.weightDecay = doubleOption(p, "weight-decay", 0, 1);
    const QString scheduler = choice(p, "scheduler", {QStringLiteral("none"), QStringLiteral("step"), QStringLiteral("multistep"), QStringLiteral("cosine")});
    o.schedule.kind = scheduler == QLatin1String("step")        ? Schedule::Step
                      : scheduler == QLatin1String("multistep") ? Schedule::MultiStep
                      : scheduler == QLatin1String("cosine")    ? Schedule::Cosine
                                                                : Schedule::None;
    o.schedule.stepSize = intOption(p, "step-size", 1);
    for (const QString &m : p.value(QStringLiteral("milestones")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        o.schedule.milestones.push_back(m.toInt(&ok));
        if (!ok || o.schedule.milestones.back() < 0)
            throw cli::UsageError(Text::tr("--milestones expects epochs separated by commas, got '%1'").arg(p.value(QStringLiteral("milestones"))));
    }
    o.schedule.gamma = cli::number(p.value(QStringLiteral("gamma")), QStringLiteral("--gamma"), {0, 10, true, false});
    o.schedule.tMax = intOption(p, "t-max", 1);
    o.patience = intOption(p, "patience", 1);
    o.epochs = intOption(p, "epochs", 1);
    o.dropout = doubleOption(p, "dropout", 0, 1);
    o.shuffle = choice(p, "shuffle", {QStringLiteral("paper"), QStringLiteral("none")}) == QLatin1String("paper");
    o.seed = seedOption(p, "seed");
    o.threads = intOption(p, "threads", 1);
    o.keepLastEpoch = choice(p, "keep", {QStringLiteral("best"), QStringLiteral("last")}) == QLatin1String("last");
    r.initPath = p.value(QStringLiteral("init"));
    r.resumeDir = p.value(QStringLiteral("resume"));
    r.name = p.value(QStringLiteral("name"));
    r.outPath = p.value(QStringLiteral("out"));
    r.jobs = cli::jobsOption(p);
    return r;
}

QString number(double v) { return QString::number(v, 'g', 6); }

QJsonObject runOne(const TrainingRequest &r, const QString &label)
{
    TrainingCallbacks cb;
    cb.cancel = &g_cancel;
    cb.onData = [&](qsizetype done, qsizetype total) { cli::reportProgress(done, total, Text::tr("reading the data")); };
    cb.onSplit = [&](const SplitData &d) {
        cli::printError(Text::tr("%1data: %2 train (%3 frames), %4 validation, %5 test recordings")
                            .arg(label).arg(d.train.keys.size()).arg(d.train.frames()).arg(d.validation.keys.size()).arg(d.test.keys.size()));
    };
    cb.onEpoch = [&](const EpochRecord &e, const TrainingRun &run) {
        cli::printLine(Text::tr("%1epoch %2/%3  train %4  validation %5  lr %6  %7 s%8")
                           .arg(label).arg(e.epoch + 1).arg(run.options().epochs).arg(number(e.trainLoss), number(e.validationLoss),
                                                                                      number(e.learningRate))
                           .arg(e.seconds, 0, 'f', 2)
                           .arg(run.bestEpoch() == e.epoch ? Text::tr("  best") : QString()));
        std::fflush(stdout);  // a line per epoch as it ends, also into a pipe or a Slurm log
    };
    const TrainingOutcome out = trainModel(r, cb);
    if (out.cancelled) {
        cli::printError(Text::tr("aubs train: cancelled; the last finished epoch is kept in %1: continue with --resume %1").arg(out.stateDir));
        return {{QStringLiteral("cancelled"), true}, {QStringLiteral("state"), out.stateDir}};
    }
    const metrics::Scores &m = out.testSummary.mean;
    cli::printLine(Text::tr("%1test (%2 recordings, epoch %3 kept: %4): RMSE %5  R2 %6  precision %7  recall %8")
                       .arg(label).arg(out.testSummary.recordings).arg(out.model.training.keptEpoch).arg(out.model.training.keptRule)
                       .arg(number(m.rmse), number(m.r2), number(m.precision), number(m.recall)));
    cli::printLine(Text::tr("%1wrote %2, %3, %4, %5").arg(label, out.modelPath, out.manifestPath, out.metricsPath, out.predictionsDir));
    return {{QStringLiteral("model"), out.modelPath}, {QStringLiteral("manifest"), out.manifestPath},
            {QStringLiteral("test"), out.model.training.testMetrics}, {QStringLiteral("kept_epoch"), out.model.training.keptEpoch}};
}

// The sweep file: {"configs": [{"name": "...", "<option>": value, ...}, ...]}, each entry's
// values given to the same parser as the command line's (after it, so they override it).
std::vector<QStringList> sweepArguments(const QString &path)
{
    const QJsonDocument doc = readJsonFile(path, 1 << 20);
    const QJsonArray configs = doc.object().value(QLatin1String("configs")).toArray();
    if (configs.isEmpty())
        throw FileError(path, Text::tr("expected {\"configs\": [{\"name\": ..., option: value, ...}, ...]} with at least one configuration"));
    std::vector<QStringList> out;
    QStringList names;
    for (qsizetype i = 0; i < configs.size(); ++i) {
        const QJsonObject c = configs[i].toObject();
        const QString name = c.value(QLatin1String("name")).toString();
        if (name.isEmpty() || name.contains(QLatin1Char('/')) || names.contains(name))
            throw FileError(path, Text::tr("configs[%1] needs a \"name\" of its own, usable as a file name").arg(i));
        names << name;
        QStringList args{QStringLiteral("--name"), name};
        for (auto it = c.begin(); it != c.end(); ++it) {
            if (it.key() == QLatin1String("name"))
                continue;
            if (it.value().isArray() || it.value().isObject() || it.value().isNull())
                throw FileError(path, Text::tr("configs[%1].%2 must be a number or a string").arg(i).arg(it.key()));
            args << QStringLiteral("--") + it.key() << (it.value().isString() ? it.value().toString() : QString::number(it.value().toDouble(), 'g', 17));
        }
        out.push_back(args);
    }
    return out;
}

int run(const QStringList &args)
{
    QCommandLineParser parser;
    addOptions(parser);
    const QString description =
        Text::tr("Trains the paper's GRUNetPack (GRU 17 -> H, Linear -> 52, Dropout, ReLU) with Adam, early stopping on the\n"
           "validation loss, PyTorch's losses and schedulers, on the paper's split; prints one line per epoch\n"
           "and the test metrics (core/metrics) of the kept weights. The training state is saved after every\n"
           "epoch in MODEL.training/; Ctrl+C stops, --resume MODEL.training continues to the same weights.\n"
           "Example: aubs train --pairs aligned/ --out GRUNetPack_RMSELoss_whole.pth");
    cli::parseOrExit(parser, QStringLiteral("train"), description, args);
    if (!parser.isSet(QStringLiteral("out")))
        throw cli::UsageError(Text::tr("--out MODEL.pth (or, with --sweep, a folder) is required"));
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);

    if (parser.isSet(QStringLiteral("resume"))) {
        // A resumed run continues with the options and split saved in its state.
        QStringList ignored;
        for (const char *o : {"split", "split-seed", "fractions", "hidden", "batch", "loss", "lr", "weight-decay", "scheduler",
                              "step-size", "milestones", "gamma", "t-max", "patience", "epochs", "dropout", "init", "shuffle",
                              "seed", "threads", "keep"})
            if (parser.isSet(QLatin1String(o)))
                ignored << QStringLiteral("--") + QLatin1String(o);
        if (!ignored.isEmpty())
            cli::printError(Text::tr("aubs train: --resume continues with the run's saved options; ignored: %1").arg(ignored.join(QStringLiteral(" "))));
    }
    QJsonArray outcomes;
    if (!parser.isSet(QStringLiteral("sweep"))) {
        outcomes.append(runOne(requestFrom(parser), QString()));
    } else {
        const cli::Shard shard = cli::shardOption(parser);
        const QString outDir = parser.value(QStringLiteral("out"));
        if (!QDir().mkpath(outDir))
            throw FileError(outDir, Text::tr("cannot create the output folder"));
        const std::vector<QStringList> configs = sweepArguments(parser.value(QStringLiteral("sweep")));
        for (size_t i = 0; i < configs.size(); ++i) {
            if (!shard.contains(qsizetype(i)))
                continue;
            QCommandLineParser one;
            addOptions(one);
            if (!one.parse(args + configs[i]))  // the command line, then the configuration's overrides
                throw FileError(parser.value(QStringLiteral("sweep")), Text::tr("configuration %1: %2").arg(configs[i][1], one.errorText()));
            TrainingRequest r = requestFrom(one);
            r.outPath = QDir(outDir).filePath(configs[i][1] + QStringLiteral(".pth"));
            r.resumeDir.clear();
            const QJsonObject o = runOne(r, configs[i][1] + QStringLiteral(": "));
            outcomes.append(o);
            if (o.value(QLatin1String("cancelled")).toBool())
                break;
        }
    }
    if (parser.isSet(QStringLiteral("json")))
        cli::printJson(QJsonDocument(outcomes));
    return g_cancel ? cli::kExitFailure : cli::kExitOk;
}

aubs::cli::CommandRegistration reg("train", QT_TRANSLATE_NOOP("aubs::cli::Commands", "train the paper's GRUNetPack (PyTorch-exact) and evaluate it on the test split"), &run);

}  // namespace
