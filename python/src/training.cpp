// Training from Python: aubs.split() (the paper's split exactly as PyTorch's random_split, or by
// participant) and aubs.train(), the same run as `aubs train` and the Training panel
// (core/train/model_training.h), with the epochs reported to a Python callback and Ctrl+C
// stopping it after the epoch in progress is abandoned, its state kept for resume.

#include "bindings.h"

#include "core/train/model_training.h"
#include "core/train/split.h"

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <QJsonDocument>

namespace aubs::python {

namespace {

train::Loss lossFromName(const std::string &name)
{
    if (name == "rmse")
        return train::Loss::Rmse;
    if (name == "mse")
        return train::Loss::Mse;
    if (name == "l1")
        return train::Loss::L1;
    throw py::value_error("loss must be 'rmse', 'mse' or 'l1', got '" + name + "'");
}

train::Schedule::Kind scheduleFromName(const std::string &name)
{
    if (name == "none")
        return train::Schedule::None;
    if (name == "step")
        return train::Schedule::Step;
    if (name == "multistep")
        return train::Schedule::MultiStep;
    if (name == "cosine")
        return train::Schedule::Cosine;
    throw py::value_error("scheduler must be 'none', 'step', 'multistep' or 'cosine', got '" + name + "'");
}

train::SplitBy splitByFromName(const std::string &name)
{
    if (name == "recording")
        return train::SplitBy::Recording;
    if (name == "participant")
        return train::SplitBy::Participant;
    throw py::value_error("by must be 'recording' or 'participant', got '" + name + "'");
}

py::dict epochDict(const train::EpochRecord &r)
{
    py::dict d;
    d["epoch"] = r.epoch;
    d["train_loss"] = r.trainLoss;
    d["validation_loss"] = r.validationLoss;
    d["learning_rate"] = r.learningRate;
    d["seconds"] = r.seconds;
    return d;
}

}  // namespace

void registerTraining(py::module_ &m)
{
    m.def(
        "split",
        [](const std::vector<std::string> &keys, quint64 seed, const std::vector<double> &fractions,
           const std::string &by) {
            train::SplitOptions options;
            options.seed = seed;
            options.fractions = fractions;
            options.by = splitByFromName(by);
            if (qint64(keys.size()) > train::kMaxSplitKeys)
                throw py::value_error("too many keys");
            const train::Split s = train::splitKeys(qstrList(keys), options);
            py::dict d;
            d["train"] = strList(s.train);
            d["validation"] = strList(s.validation);
            d["test"] = strList(s.test);
            return d;
        },
        py::arg("keys"), py::arg("seed") = train::kPaperSeed, py::arg("fractions") = train::kPaperFractions,
        py::arg("by") = "recording",
        "The paper's split: keys sorted, then torch.utils.data.random_split(keys, fractions, "
        "generator=torch.Generator().manual_seed(seed)) exactly; by='participant' keeps each speaker in one part.");

    m.def(
        "train",
        [](const std::string &out, const std::string &pairs, const std::string &openfaceDir, const std::string &arkitDir,
           const std::string &split, int hidden, int batch, const std::string &loss, double lr, double weightDecay,
           const std::string &scheduler, int stepSize, const std::vector<int> &milestones, double gamma, int tMax,
           int patience, int epochs, double dropout, quint64 seed, int threads, bool keepLastEpoch,
           const std::string &init, const std::string &resume, const std::function<void(py::dict)> &onEpoch) {
            if (pairs.empty() == (openfaceDir.empty() || arkitDir.empty()))
                throw py::value_error("give pairs= (aubs lag --export-aligned's folder) or both openface_dir= and arkit_dir=");
            train::TrainingRequest r;
            r.pairsDir = qstr(pairs);
            r.openFaceDir = qstr(openfaceDir);
            r.arkitDir = qstr(arkitDir);
            r.splitSpec = qstr(split);
            r.splitOptions.seed = seed;
            r.options.hidden = hidden;
            r.options.batchSize = batch;
            r.options.loss = lossFromName(loss);
            r.options.adam.learningRate = lr;
            r.options.adam.weightDecay = weightDecay;
            r.options.schedule.kind = scheduleFromName(scheduler);
            r.options.schedule.stepSize = stepSize;
            r.options.schedule.milestones = milestones;
            r.options.schedule.gamma = gamma;
            r.options.schedule.tMax = tMax;
            r.options.patience = patience;
            r.options.epochs = epochs;
            r.options.dropout = dropout;
            r.options.seed = seed;
            r.options.threads = std::max(1, threads);
            r.options.keepLastEpoch = keepLastEpoch;
            r.initPath = qstr(init);
            r.resumeDir = qstr(resume);
            r.outPath = qstr(out);
            r.jobs = r.options.threads;
            std::atomic_bool cancel = false;
            train::TrainingCallbacks callbacks;
            callbacks.cancel = &cancel;
            std::exception_ptr callbackError;
            callbacks.onEpoch = [&](const train::EpochRecord &record, const train::TrainingRun &) {
                py::gil_scoped_acquire acquire;
                try {
                    if (PyErr_CheckSignals() != 0)
                        throw py::error_already_set();
                    if (onEpoch)
                        onEpoch(epochDict(record));
                } catch (...) {
                    // Ctrl+C or the callback's own error: stop after this epoch, re-raised below.
                    callbackError = std::current_exception();
                    cancel = true;
                }
            };
            train::TrainingOutcome outcome;
            {
                py::gil_scoped_release release;
                outcome = train::trainModel(r, callbacks);
            }
            if (callbackError)
                std::rethrow_exception(callbackError);
            py::dict d;
            d["cancelled"] = outcome.cancelled;
            d["model"] = str(outcome.modelPath);
            d["manifest"] = str(outcome.manifestPath);
            d["test_metrics_file"] = str(outcome.metricsPath);
            d["test_predictions"] = str(outcome.predictionsDir);
            d["state"] = str(outcome.stateDir);
            d["manifest_json"] = py::module_::import("json").attr("loads")(
                QJsonDocument(train::manifestJson(outcome.model)).toJson(QJsonDocument::Compact).toStdString());
            return d;
        },
        py::kw_only(), py::arg("out"), py::arg("pairs") = "", py::arg("openface_dir") = "", py::arg("arkit_dir") = "",
        py::arg("split") = "paper", py::arg("hidden") = 256, py::arg("batch") = 8, py::arg("loss") = "rmse",
        py::arg("lr") = 1e-3, py::arg("weight_decay") = 0.0, py::arg("scheduler") = "none", py::arg("step_size") = 30,
        py::arg("milestones") = std::vector<int>{}, py::arg("gamma") = 0.1, py::arg("t_max") = 100,
        py::arg("patience") = 10, py::arg("epochs") = 100, py::arg("dropout") = 0.1, py::arg("seed") = 42,
        py::arg("threads") = 1, py::arg("keep_last_epoch") = false, py::arg("init") = "", py::arg("resume") = "",
        py::arg("on_epoch") = nullptr,
        "Trains GRUNetPack as `aubs train` does and writes OUT.pth (torch.load(weights_only=True) loads it), "
        "the .aubsmodel manifest, the test metrics and predictions. on_epoch(dict) is called after each epoch.");
}

}  // namespace aubs::python
