#include "core/train/model_training.h"

#include "core/infer/gru_network.h"
#include "core/infer/torch_checkpoint.h"
#include "core/io/atomic_write.h"
#include "core/io/blendshape_writer.h"
#include "core/io/file_error.h"
#include "core/metrics/recording_metrics.h"
#include "core/model/vocabulary.h"
#include "core/train/torch_checkpoint_writer.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

namespace aubs::train {

namespace {

// Messages name their context in full: lupdate takes a function returning infer::... for a member
// of a class `infer` and would misfile a Text::tr inside it.

constexpr double kInitStddev = 0.01;  // the paper's N(0, 0.01)
constexpr qint64 kMaxStateBytes = 1LL << 30;

QString stem(const QString &outPath)
{
    const QFileInfo f(outPath);
    return f.dir().filePath(f.completeBaseName());
}

QString lossName(Loss l)
{
    return l == Loss::L1 ? QStringLiteral("l1") : l == Loss::Mse ? QStringLiteral("mse") : QStringLiteral("rmse");
}

QString scheduleName(Schedule::Kind k)
{
    switch (k) {
    case Schedule::Step: return QStringLiteral("step");
    case Schedule::MultiStep: return QStringLiteral("multistep");
    case Schedule::Cosine: return QStringLiteral("cosine");
    case Schedule::None: break;
    }
    return QStringLiteral("none");
}

infer::GruWeights initialFrom(const TrainingRequest &r)
{
    if (r.initPath.isEmpty())
        return initialWeights(17, r.options.hidden, 52, kInitStddev, r.options.seed);
    const infer::StateDict d = infer::readTorchCheckpoint(r.initPath);
    auto tensor = [&](const char *key, std::vector<qint64> shape) -> const infer::Tensor & {
        const infer::Tensor *t = d.find(QLatin1String(key));
        if (!t || t->shape != shape) {
            QStringList want;
            for (qint64 s : shape)
                want << QString::number(s);
            throw FileError(r.initPath, QCoreApplication::translate("aubs::train::ModelTraining", "%1 must have shape (%2) for a GRUNetPack of hidden size %3 (17 inputs, 52 "
                                           "outputs)%4").arg(QLatin1String(key), want.join(QStringLiteral(", ")))
                                          .arg(r.options.hidden)
                                          .arg(t ? QString() : QCoreApplication::translate("aubs::train::ModelTraining", ": the checkpoint has no such tensor")));
        }
        return *t;
    };
    const qint64 h = r.options.hidden;
    auto matrix = [&](const char *key, qint64 rows, qint64 cols) {
        const infer::Tensor &t = tensor(key, {rows, cols});
        return Eigen::MatrixXf(Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(t.values.data(), rows, cols));
    };
    auto vector = [&](const char *key, qint64 n) {
        const infer::Tensor &t = tensor(key, {n});
        return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXf>(t.values.data(), n));
    };
    return {matrix("gru.weight_ih_l0", 3 * h, 17), matrix("gru.weight_hh_l0", 3 * h, h), matrix("linear.weight", 52, h),
            vector("gru.bias_ih_l0", 3 * h), vector("gru.bias_hh_l0", 3 * h), vector("linear.bias", 52)};
}

Track blendShapeTrack(const infer::FrameMatrix &m, const QString &path)
{
    std::vector<double> times(size_t(m.cols()));
    for (size_t i = 0; i < times.size(); ++i)
        times[i] = double(i) / 60.0;
    Track t(vocab::arkitLiveLinkOrder(), m.transpose(), std::move(times), 60.0, TrackKind::BlendShapes);
    SourceInfo s;
    s.path = path;
    t.setSource(s);
    return t;
}

// The kept weights on the test part: core/metrics' evaluation of each recording, and the tracks.
void evaluateTest(const infer::GruWeights &w, const SplitPart &test, const QString &predictionsDir, int threads,
                  TrainingOutcome &out)
{
    const infer::GruNetwork network(QStringLiteral("GRUNetPack"), w, true);
    std::vector<const infer::FrameMatrix *> inputs;
    for (const TrainingSequence &s : test.sequences)
        inputs.push_back(&s.input);
    const std::vector<infer::FrameMatrix> predictions = network.predict(inputs, threads);
    const QString set = out.model.name;
    out.testResult.predictionSets = {set};
    out.testResult.settings = metrics::settingsJson({}, {});
    if (!QDir().mkpath(predictionsDir))
        throw FileError(predictionsDir, QCoreApplication::translate("aubs::train::ModelTraining", "cannot create the folder"));
    for (size_t i = 0; i < predictions.size(); ++i) {
        const QString key = test.keys[qsizetype(i)];
        const QString predPath = QDir(predictionsDir).filePath(QStringLiteral("_pred_") + key + QStringLiteral(".csv"));
        const Track gt = blendShapeTrack(test.sequences[i].target, test.targetPaths[qsizetype(i)]);
        const Track pred = blendShapeTrack(predictions[i], predPath);
        writePaperCsv(pred, predPath);
        metrics::RecordingMetrics m = metrics::evaluate(gt, pred, {});
        m.key = *KeyPattern::paper().match(key + QStringLiteral(".csv"));
        m.predictionSet = set;
        m.groundTruthPath = gt.source().path;
        m.predictionPath = predPath;
        out.testResult.recordings.push_back(std::move(m));
    }
    out.testResult.sortRecordings();
    std::vector<const metrics::RecordingMetrics *> rows;
    for (const auto &r : out.testResult.recordings)
        rows.push_back(&r);
    out.testSummary = metrics::summarise(rows, {0, 42, 0.95});
}

QJsonObject summaryJson(const metrics::Summary &s)
{
    const metrics::Scores &m = s.mean;
    return {{QStringLiteral("recordings"), s.recordings}, {QStringLiteral("frames"), double(s.frames)},
            {QStringLiteral("rmse"), m.rmse},             {QStringLiteral("mae"), m.mae},
            {QStringLiteral("r2"), m.r2},                 {QStringLiteral("cosine"), m.cosine},
            {QStringLiteral("precision"), m.precision},   {QStringLiteral("recall"), m.recall}};
}

}  // namespace

QString manifestPathFor(const QString &outPath) { return stem(outPath) + QStringLiteral(".aubsmodel"); }
QString metricsPathFor(const QString &outPath) { return stem(outPath) + QStringLiteral(".test-metrics.json"); }
QString predictionsDirFor(const QString &outPath) { return stem(outPath) + QStringLiteral(".test-predictions"); }
QString stateDirFor(const QString &outPath) { return stem(outPath) + QStringLiteral(".training"); }

QJsonObject optionsJson(const TrainingOptions &o)
{
    QJsonArray milestones;
    for (int m : o.schedule.milestones)
        milestones.append(m);
    return {{QStringLiteral("hidden"), o.hidden},
            {QStringLiteral("batch_size"), o.batchSize},
            {QStringLiteral("loss"), lossName(o.loss)},
            {QStringLiteral("lr"), o.adam.learningRate},
            {QStringLiteral("beta1"), o.adam.beta1},
            {QStringLiteral("beta2"), o.adam.beta2},
            {QStringLiteral("eps"), o.adam.eps},
            {QStringLiteral("weight_decay"), o.adam.weightDecay},
            {QStringLiteral("scheduler"), scheduleName(o.schedule.kind)},
            {QStringLiteral("step_size"), o.schedule.stepSize},
            {QStringLiteral("milestones"), milestones},
            {QStringLiteral("gamma"), o.schedule.gamma},
            {QStringLiteral("t_max"), o.schedule.tMax},
            {QStringLiteral("eta_min"), o.schedule.etaMin},
            {QStringLiteral("patience"), o.patience},
            {QStringLiteral("epochs"), o.epochs},
            {QStringLiteral("dropout"), o.dropout},
            {QStringLiteral("shuffle"), o.shuffle ? QStringLiteral("paper") : QStringLiteral("none")},
            {QStringLiteral("seed"), QString::number(o.seed)},
            {QStringLiteral("threads"), o.threads},
            {QStringLiteral("keep"), o.keepLastEpoch ? QStringLiteral("last") : QStringLiteral("best")}};
}

TrainingOutcome trainModel(const TrainingRequest &r, const TrainingCallbacks &cb)
{
    QElapsedTimer clock;
    clock.start();
    if (r.outPath.isEmpty())
        throw std::invalid_argument("no output path");
    TrainingOutcome out;
    out.modelPath = r.outPath;
    out.manifestPath = manifestPathFor(r.outPath);
    out.metricsPath = metricsPathFor(r.outPath);
    out.predictionsDir = predictionsDirFor(r.outPath);
    out.stateDir = r.resumeDir.isEmpty() ? stateDirFor(r.outPath) : r.resumeDir;
    const QString statePath = QDir(out.stateDir).filePath(QStringLiteral("training.state"));
    const QString splitPath = QDir(out.stateDir).filePath(QStringLiteral("split.json"));
    QStringList inputs{r.initPath};
    if (!r.resumeDir.isEmpty())
        inputs << statePath << splitPath;
    if (QFileInfo(r.splitSpec).isFile())
        inputs << r.splitSpec;
    inputs.removeAll(QString());
    for (const QString &o : {out.modelPath, out.manifestPath, out.metricsPath})
        refuseOutputOntoInputs(o, inputs);

    DataOptions dataOptions{r.jobs, cb.onData, cb.cancel};
    TrainingData data = r.pairsDir.isEmpty() ? readOpenFaceArkit(r.openFaceDir, r.arkitDir, dataOptions)
                                             : readPairsFolder(r.pairsDir, dataOptions);
    TrainedModel &model = out.model;
    model.training.dataSources = data.sources;
    model.training.dataKind = r.pairsDir.isEmpty() ? QStringLiteral("openface+arkit") : QStringLiteral("pairs");

    // The split: the resumed run's own, a file, or made from the keys.
    Split split;
    QString splitSource = r.splitSpec;
    if (!r.resumeDir.isEmpty()) {
        split = readSplitFile(splitPath);
    } else if (r.splitSpec == QLatin1String("paper") || r.splitSpec == QLatin1String("participant")) {
        SplitOptions o = r.splitOptions;
        o.by = r.splitSpec == QLatin1String("participant") ? SplitBy::Participant : SplitBy::Recording;
        try {
            split = splitKeys(data.keys(), o);
        } catch (const std::invalid_argument &e) {
            throw FileError(data.sources.join(QStringLiteral(", ")), QString::fromUtf8(e.what()));
        }
    } else {
        split = readSplitFile(r.splitSpec);
        splitSource = QFileInfo(r.splitSpec).absoluteFilePath();
    }
    model.training.split = split;
    model.training.splitSource = splitSource;
    model.training.splitOptions = r.splitOptions;
    SplitData parts = takeSplit(std::move(data), split, r.resumeDir.isEmpty() ? r.splitSpec : splitPath);
    if (cb.onSplit)
        cb.onSplit(parts);

    // The run: restored from its state, or new; its state saved after every epoch.
    std::optional<TrainingRun> run;
    if (!r.resumeDir.isEmpty()) {
        QFile f(statePath);
        if (!f.open(QIODevice::ReadOnly))
            throw FileError(statePath, QCoreApplication::translate("aubs::train::ModelTraining", "cannot open the training state: %1").arg(f.errorString()));
        if (f.size() > kMaxStateBytes)
            throw FileError(statePath, QCoreApplication::translate("aubs::train::ModelTraining", "a training state of %1 bytes is too large").arg(f.size()));
        try {
            run.emplace(TrainingRun::restore(f.readAll(), parts.train.sequences, parts.validation.sequences));
        } catch (const std::invalid_argument &e) {
            throw FileError(statePath, QString::fromUtf8(e.what()));
        }
    } else {
        try {
            run.emplace(r.options, parts.train.sequences, parts.validation.sequences, initialFrom(r));
        } catch (const std::invalid_argument &e) {
            throw FileError(r.initPath.isEmpty() ? r.outPath : r.initPath, QString::fromUtf8(e.what()));
        }
        if (!QDir().mkpath(out.stateDir))
            throw FileError(out.stateDir, QCoreApplication::translate("aubs::train::ModelTraining", "cannot create the folder for the training state"));
        writeFileAtomically(splitPath, QJsonDocument(splitToJson(split)).toJson(QJsonDocument::Compact));
    }
    for (const EpochRecord &e : run->history())
        if (cb.onEpoch)
            cb.onEpoch(e, *run);
    while (!run->finished()) {
        const size_t before = run->history().size();
        run->runEpoch(cb.cancel, cb.onBatch);
        if (run->history().size() == before) {  // cancelled: the epoch was abandoned whole
            out.cancelled = true;
            return out;
        }
        writeFileAtomically(statePath, run->saveState());
        if (cb.onEpoch)
            cb.onEpoch(run->history().back(), *run);
    }

    const TrainingOptions &o = run->options();
    model.name = r.name.isEmpty() ? QCoreApplication::translate("aubs::train::ModelTraining", "GRUNetPack H=%1").arg(o.hidden) : r.name;
    model.description = QCoreApplication::translate("aubs::train::ModelTraining", "GRUNetPack (GRU 17 -> %1, Linear -> 52, ReLU) trained by aubs %2 on %3 recordings")
                            .arg(o.hidden).arg(QStringLiteral(AUBS_VERSION)).arg(parts.train.keys.size());
    model.weightsFile = QFileInfo(r.outPath).fileName();
    TrainingProvenance &t = model.training;
    t.hyperparameters = optionsJson(o);
    for (const EpochRecord &e : run->history())
        t.epochs.append(QJsonObject{{QStringLiteral("epoch"), e.epoch + 1},
                                    {QStringLiteral("train_loss"), e.trainLoss},
                                    {QStringLiteral("validation_loss"), e.validationLoss},
                                    {QStringLiteral("learning_rate"), e.learningRate},
                                    {QStringLiteral("seconds"), e.seconds}});
    t.keptEpoch = (o.keepLastEpoch ? int(run->history().size()) - 1 : run->bestEpoch()) + 1;
    t.keptRule = o.keepLastEpoch ? QStringLiteral("last epoch (the paper's notebook)") : QStringLiteral("best validation loss");

    evaluateTest(run->resultWeights(), parts.test, out.predictionsDir, o.threads, out);
    t.testMetrics = summaryJson(out.testSummary);
    double trained = 0;
    for (const EpochRecord &e : run->history())
        trained += e.seconds;
    t.seconds = std::max(trained, double(clock.elapsed()) / 1000.0);
    t.finishedAt = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);

    metrics::writeResultFile(out.metricsPath, out.testResult, metrics::summariseBySet(out.testResult.recordings, {0, 42, 0.95}), false);
    writeGruCheckpoint(out.modelPath, run->resultWeights());
    writeModelManifest(out.manifestPath, model);
    return out;
}

}  // namespace aubs::train
