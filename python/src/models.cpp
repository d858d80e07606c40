// aubs.Model: the paper's GRUNetPack and its variants (a .pth read without running any code, a
// .aubsmodel manifest, or the FACS baseline), run on AU tracks exactly as `aubs infer` runs them,
// and stepped one frame at a time as the live view does.

#include "bindings.h"

#include "core/infer/model.h"
#include "core/infer/prediction.h"

#include <pybind11/stl.h>

#include <QThread>
#include <cstring>

namespace aubs::python {

namespace {

struct PyModel {
    infer::Model model;
};

// One frame in, one frame out, the network's state kept between calls.
struct PyStream {
    std::shared_ptr<const infer::Network> network;  // keeps the weights alive while streaming
    std::unique_ptr<infer::StreamingPredictor> predictor;
};

py::array_t<float> matrixToFrames(const infer::FrameMatrix &m)
{
    // FrameMatrix is features x frames, column-major: as a frames x features C-order array it is
    // the same bytes, so this is one copy out of the temporary.
    py::array_t<float> out({py::ssize_t(m.cols()), py::ssize_t(m.rows())});
    std::memcpy(out.mutable_data(), m.data(), size_t(m.size()) * sizeof(float));
    return out;
}

}  // namespace

void registerModels(py::module_ &m)
{
    py::class_<PyStream>(m, "Stream", "A model run one frame at a time (the live path).")
        .def("step",
             [](PyStream &s, const py::array_t<float, py::array::c_style | py::array::forcecast> &frame) {
                 if (frame.ndim() != 1 || frame.shape(0) != s.network->inputSize())
                     throw py::value_error("step takes one frame of " + std::to_string(s.network->inputSize()) +
                                           " network inputs (the prepared AU intensities, see Model.prepare)");
                 py::array_t<float> out(s.network->outputSize());
                 s.predictor->step(frame.data(), out.mutable_data());
                 return out;
             },
             py::arg("frame"), "One frame of network input in, one frame of blend shapes out.")
        .def("reset", [](PyStream &s) { s.predictor->reset(); }, "Back to the state before the first frame.");

    py::class_<PyModel>(m, "Model")
        .def_static(
            "load",
            [](const std::string &spec, const std::string &architecture) {
                PyModel pm;
                py::gil_scoped_release release;
                pm.model = infer::loadModel(qstr(spec), qstr(architecture));
                return pm;
            },
            py::arg("spec"), py::arg("architecture") = "",
            "'baseline', a .pth state_dict of the paper's code, or a .aubsmodel manifest. Raises aubs.FileError.")
        .def_property_readonly("name", [](const PyModel &p) { return str(p.model.info.name); })
        .def_property_readonly("architecture", [](const PyModel &p) { return str(p.model.info.architecture); })
        .def_property_readonly("inputs", [](const PyModel &p) { return strList(p.model.info.inputChannels); })
        .def_property_readonly("outputs", [](const PyModel &p) { return strList(p.model.info.outputChannels); })
        .def_property_readonly("rate", [](const PyModel &p) { return p.model.info.rateHz; })
        .def_property_readonly("provenance", [](const PyModel &p) { return str(p.model.info.provenance()); })
        .def(
            "predict",
            [](const PyModel &p, const py::object &au, bool raw, int threads) {
                const TrackPtr track = trackArgument(au);
                infer::PredictOptions options;
                options.raw = raw;
                options.threads = std::max(1, threads);
                py::gil_scoped_release release;
                return std::make_shared<Track>(infer::predictTrack(p.model, *track, options));
            },
            py::arg("au"), py::arg("raw") = false, py::arg("threads") = 1,
            "The blend-shape prediction for an OpenFace track (or path), its input prepared as the paper "
            "trained it (raw=True skips the moving average).")
        .def(
            "predict_many",
            [](const PyModel &p, const std::vector<py::object> &aus, bool raw, int threads) {
                std::vector<TrackPtr> tracks;
                for (const py::object &a : aus)
                    tracks.push_back(trackArgument(a));
                std::vector<const Track *> pointers;
                for (const TrackPtr &t : tracks)
                    pointers.push_back(t.get());
                infer::PredictOptions options;
                options.raw = raw;
                options.threads = threads > 0 ? threads : std::max(1, QThread::idealThreadCount());
                std::vector<Track> out;
                {
                    py::gil_scoped_release release;
                    out = infer::predictTracks(p.model, pointers, options);
                }
                std::vector<TrackPtr> result;
                for (Track &t : out)
                    result.push_back(std::make_shared<Track>(std::move(t)));
                return result;
            },
            py::arg("aus"), py::arg("raw") = false, py::arg("threads") = 0,
            "Many tracks at once on the library's threads: the same results as predict one by one.")
        .def(
            "prepare",
            [](const PyModel &p, const py::object &au, bool raw) {
                const TrackPtr track = trackArgument(au);
                infer::FrameMatrix input;
                {
                    py::gil_scoped_release release;
                    input = infer::prepareInput(p.model.info, *track, raw);
                }
                return matrixToFrames(input);
            },
            py::arg("au"), py::arg("raw") = false,
            "The network input for a track: frames x inputs (AU intensities times the scale, smoothed).")
        .def(
            "stream",
            [](const PyModel &p) {
                PyStream s;
                s.network = p.model.network;
                s.predictor = p.model.network->stream();
                return s;
            },
            "A Stream for step(): the live path, frame by frame.");
}

}  // namespace aubs::python
