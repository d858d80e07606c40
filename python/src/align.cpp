// Lag and correction: aubs.lag() of one OpenFace/ARKit pair by any method of docs/align.md (the
// paper's exactly, ncc, ncc-time), aubs.lag_table() of two folders on the library's threads, and
// aubs.correct(), the paper's correction into the model's training pair.

#include "bindings.h"

#include "core/align/lag_estimator.h"
#include "core/align/lag_table.h"
#include "core/align/paper_correction.h"

#include <pybind11/stl.h>

#include <QThread>

namespace aubs::python {

namespace {

align::LagOptions lagOptions(const std::string &method)
{
    const auto preset = align::presetByName(qstr(method));
    if (!preset)
        throw py::value_error("method must be 'paper', 'ncc' or 'ncc-time', got '" + method + "'");
    return *preset;
}

py::dict estimateDict(const align::LagEstimate &e)
{
    py::dict d;
    d["method"] = str(e.method);
    d["max_lag"] = e.maxLag;
    d["lag_samples"] = e.lagSamples;
    d["max_corr"] = e.maxCorr;
    d["delay_seconds"] = e.delaySeconds;
    d["offset_seconds"] = e.offsetSeconds;
    d["peak_ncc"] = e.peakNcc;
    d["peak_ratio"] = e.peakRatio;
    d["reference_rate"] = e.referenceRateHz;
    d["target_rate"] = e.targetRateHz;
    d["reference_samples"] = e.referenceSamples;
    d["target_samples"] = e.targetSamples;
    d["lag_rate"] = e.lagRateHz;
    return d;
}

}  // namespace

void registerAlign(py::module_ &m)
{
    m.def(
        "_lag",
        [](const py::object &openface, const py::object &arkit, const std::string &method) {
            const align::LagOptions options = lagOptions(method);
            const TrackPtr reference = trackArgument(openface), target = trackArgument(arkit);
            align::LagEstimate e;
            {
                py::gil_scoped_release release;
                e = align::estimateLag(*reference, *target, options);
            }
            return estimateDict(e);
        },
        py::arg("openface"), py::arg("arkit"), py::arg("method") = "paper");

    m.def(
        "_lag_table",
        [](const std::string &openFaceDir, const std::string &arkitDir, const std::string &method, int jobs) {
            align::LagBatchOptions options;
            options.lag = lagOptions(method);
            options.jobs = jobs > 0 ? jobs : std::max(1, QThread::idealThreadCount());
            std::vector<align::LagRow> rows;
            align::Pairing pairing;
            {
                py::gil_scoped_release release;
                pairing = align::pairLagFiles(qstr(openFaceDir), qstr(arkitDir), KeyPattern::paper(),
                                              align::paperArkitKeyPattern());
                rows = align::computeLagTable(pairing.pairs, options);
            }
            py::list out;
            for (const align::LagRow &r : rows) {
                py::dict d = estimateDict(r.estimate);
                d["key"] = str(r.files.key);
                d["openface_path"] = str(r.files.openFacePath);
                d["arkit_path"] = str(r.files.arkitPath);
                d["outlier"] = r.outlier;
                d["error"] = str(r.error);
                out.append(d);
            }
            return out;
        },
        py::arg("openface_dir"), py::arg("arkit_dir"), py::arg("method") = "paper", py::arg("jobs") = 0);

    m.def(
        "_correct",
        [](const py::object &openface, const py::object &arkit, int maxLag, int window) {
            const TrackPtr reference = trackArgument(openface), target = trackArgument(arkit);
            std::shared_ptr<Track> au, shapes;
            {
                py::gil_scoped_release release;
                align::AlignedPair pair = align::paperCorrection(*reference, *target, maxLag, window);
                au = std::make_shared<Track>(std::move(pair.reference));
                shapes = std::make_shared<Track>(std::move(pair.target));
            }
            return py::make_tuple(au, shapes);
        },
        py::arg("openface"), py::arg("arkit"), py::arg("max_lag"), py::arg("window") = 6);
}

}  // namespace aubs::python
