// The paper's metrics: aubs.metrics() of one ground-truth/prediction pair (Tracks, arrays made
// into Tracks, or paths), and aubs.metrics_folder() of data-set folders through the same run as
// `aubs metrics` (core/metrics/metrics_run.h), returning what its --json prints.

#include "bindings.h"

#include "core/metrics/metrics_run.h"
#include "core/metrics/recording_metrics.h"

#include <pybind11/stl.h>

#include <QJsonDocument>
#include <QThread>

namespace aubs::python {

namespace {

metrics::MetricOptions metricOptions(const std::string &mode, double threshold, double offset)
{
    const auto m = metrics::modeFromName(qstr(mode));
    if (!m)
        throw py::value_error("mode must be 'paper' or 'time', got '" + mode + "'");
    if (!(threshold >= 0) || !std::isfinite(threshold))
        throw py::value_error("threshold must be a finite number >= 0");
    if (!std::isfinite(offset))
        throw py::value_error("offset must be a finite number of seconds");
    metrics::MetricOptions o;
    o.align.mode = *m;
    o.align.predictionOffset = offset;
    o.activation.threshold = threshold;
    return o;
}

py::dict scoresDict(const metrics::Scores &s)
{
    py::dict d;
    d["rmse"] = s.rmse;
    d["mae"] = s.mae;
    d["r2"] = s.r2;
    d["cosine"] = s.cosine;
    d["pearson"] = s.pearson;
    d["precision"] = s.precision;
    d["recall"] = s.recall;
    d["values"] = s.values;
    return d;
}

// json.loads of Qt's JSON text: one conversion, the same numbers `aubs metrics --json` prints.
py::object toPython(const QJsonObject &o)
{
    return py::module_::import("json").attr("loads")(QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString());
}

}  // namespace

void registerMetrics(py::module_ &m)
{
    m.def(
        "_metrics",
        [](const py::object &gt, const py::object &pred, const std::string &mode, double threshold, double offset) {
            const metrics::MetricOptions options = metricOptions(mode, threshold, offset);
            const TrackPtr g = trackArgument(gt), p = trackArgument(pred);
            metrics::RecordingMetrics r;
            {
                py::gil_scoped_release release;
                r = metrics::evaluate(*g, *p, options);
            }
            py::dict d = scoresDict(r.overall);
            d["frames"] = r.frames;
            d["ground_truth_frames"] = r.groundTruthFrames;
            d["prediction_frames"] = r.predictionFrames;
            d["dropped_invalid"] = r.droppedInvalid;
            d["missing_channels"] = strList(r.missingChannels);
            py::dict shapes;
            for (const metrics::ChannelScores &c : r.channels)
                shapes[py::str(str(c.name))] = scoresDict(c.scores);
            d["shapes"] = shapes;
            return d;
        },
        py::arg("gt"), py::arg("pred"), py::arg("mode") = "paper", py::arg("threshold") = 0.0, py::arg("offset") = 0.0);

    m.def(
        "_metrics_folder",
        [](const std::string &gt, const std::vector<std::pair<std::string, std::string>> &predictions,
           const std::string &mode, double threshold, double offset, int bootstrap, quint64 seed, int jobs,
           bool perShape) {
            if (predictions.empty())
                throw py::value_error("give at least one prediction folder or file");
            if (bootstrap < 0 || bootstrap > 100000)
                throw py::value_error("bootstrap must be a number of resamples from 0 to 100000");
            metrics::MetricsRequest request;
            request.pairing.groundTruthPath = qstr(gt);
            for (const auto &[name, path] : predictions)
                request.pairing.predictions.push_back({qstr(name), qstr(path), std::nullopt});
            request.options = metricOptions(mode, threshold, offset);
            request.bootstrap.resamples = bootstrap;
            request.bootstrap.seed = seed;
            metrics::RunControl control;
            control.jobs = jobs > 0 ? jobs : std::max(1, QThread::idealThreadCount());
            metrics::MetricsRun run;
            {
                py::gil_scoped_release release;
                run = metrics::runMetrics(request, control);
            }
            if (run.result.recordings.empty())
                throw py::value_error("no ground-truth/prediction pair found under '" + gt + "'");
            return toPython(metrics::toJson(run.result, run.summaries, perShape));
        },
        py::arg("gt"), py::arg("predictions"), py::arg("mode") = "paper", py::arg("threshold") = 0.0,
        py::arg("offset") = 0.0, py::arg("bootstrap") = 2000, py::arg("seed") = 42, py::arg("jobs") = 0,
        py::arg("per_shape") = false);
}

}  // namespace aubs::python
