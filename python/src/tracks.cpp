// aubs.Track and the readers: read() any supported file (format detection, every quirk of
// docs/io.md), read_many() many files on the library's own threads, Track.from_numpy() for
// arrays made in Python. A Track's .values, .timestamps and .valid are read-only NumPy views of
// the C++ track (no copy; the array's base keeps the track alive).

#include "bindings.h"

#include "core/io/batch_loader.h"
#include "core/io/file_error.h"
#include "core/io/format.h"

#include <pybind11/stl.h>

namespace aubs::python {

namespace {

// NumPy refuses writes into the track: its timestamps and validity must stay in step.
py::array readOnly(py::array a)
{
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

template <typename T>
py::array view(const py::object &owner, const T *data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
               const py::dtype &dtype)
{
    py::ssize_t count = 1;
    for (py::ssize_t s : shape)
        count *= s;
    if (count == 0)  // no data pointer to share: an empty array of the right shape
        return py::array(dtype, shape);
    return readOnly(py::array(dtype, shape, strides, data, owner));
}

const char *kindName(TrackKind k)
{
    switch (k) {
    case TrackKind::ActionUnits: return "action_units";
    case TrackKind::BlendShapes: return "blend_shapes";
    case TrackKind::Other: break;
    }
    return "other";
}

TrackKind kindFromName(const std::string &name)
{
    if (name == "action_units")
        return TrackKind::ActionUnits;
    if (name == "blend_shapes")
        return TrackKind::BlendShapes;
    if (name == "other")
        return TrackKind::Other;
    throw py::value_error("kind must be 'action_units', 'blend_shapes' or 'other', got '" + name + "'");
}

Format formatArgument(const std::optional<std::string> &format)
{
    if (!format)
        return Format::Unknown;
    const auto f = formatFromId(qstr(*format));
    if (!f || !isTrackFormat(*f))
        throw py::value_error("format '" + *format +
                              "' is not a track format: openface, livelinkface, plain, emotalk-npy, "
                              "mediapipe-csv, mediapipe-json, audio2face-json, or None to detect it");
    return *f;
}

ReadOptions readOptions(double rate)
{
    if (!(rate >= 0) || rate > 100000)
        throw py::value_error("rate must be 0 (the file's own) or a rate in Hz up to 100000");
    ReadOptions o;
    o.rateOverrideHz = rate;
    return o;
}

TrackPtr fromNumpy(const py::array_t<float, py::array::forcecast> &values, const std::vector<std::string> &channels,
                   double rate, const std::optional<py::array_t<double, py::array::forcecast>> &timestamps,
                   const std::string &kind)
{
    if (values.ndim() != 2)
        throw py::value_error("values must be a 2-D array (frames x channels)");
    const py::ssize_t frames = values.shape(0), count = values.shape(1);
    if (py::ssize_t(channels.size()) != count)
        throw py::value_error("values has " + std::to_string(count) + " columns but " + std::to_string(channels.size()) +
                              " channel names were given");
    if (!(rate > 0) || !std::isfinite(rate))
        throw py::value_error("rate must be a positive number of Hz");
    ChannelMatrix m(frames, count);
    const auto v = values.unchecked<2>();
    for (py::ssize_t c = 0; c < count; ++c)
        for (py::ssize_t i = 0; i < frames; ++i)
            m(i, c) = v(i, c);
    std::vector<double> times;
    if (timestamps) {
        if (timestamps->ndim() != 1 || timestamps->shape(0) != frames)
            throw py::value_error("timestamps must be 1-D with one entry per frame");
        const auto t = timestamps->unchecked<1>();
        for (py::ssize_t i = 0; i < frames; ++i) {
            if (!std::isfinite(t(i)) || (i > 0 && t(i) < t(i - 1)))
                throw py::value_error("timestamps must be finite and non-decreasing");
            times.push_back(t(i));
        }
    } else {
        times = regularTimestamps(int(frames), rate);
    }
    auto track = std::make_shared<Track>(qstrList(channels), std::move(m), std::move(times), rate, kindFromName(kind));
    return track;
}

}  // namespace

py::list strList(const QStringList &list)
{
    py::list out;
    for (const QString &s : list)
        out.append(str(s));
    return out;
}

QStringList qstrList(const std::vector<std::string> &list)
{
    QStringList out;
    for (const std::string &s : list)
        out << qstr(s);
    return out;
}

TrackPtr trackArgument(const py::object &trackOrPath)
{
    if (py::isinstance<Track>(trackOrPath))
        return trackOrPath.cast<TrackPtr>();
    if (py::isinstance<py::str>(trackOrPath) || py::hasattr(trackOrPath, "__fspath__")) {
        const QString path = qstr(py::str(py::module_::import("os").attr("fspath")(trackOrPath)));
        py::gil_scoped_release release;
        return std::make_shared<Track>(readTrack(path));
    }
    throw py::type_error("expected an aubs.Track or a path");
}

void registerTracks(py::module_ &m)
{
    py::class_<Track, TrackPtr>(m, "Track",
                                "Channels x frames of float32 with a timestamp and a validity flag per frame, as every "
                                "reader of aubs-studio produces them.")
        .def_property_readonly(
            "values",
            [](const py::object &self) {
                const Track &t = self.cast<const Track &>();
                return view(self, t.values().data(), {t.sampleCount(), t.channelCount()},
                            {py::ssize_t(sizeof(float)), py::ssize_t(sizeof(float)) * t.sampleCount()},
                            py::dtype::of<float>());
            },
            "frames x channels, float32, read-only and shared with the track (Fortran order: each channel contiguous)")
        .def_property_readonly(
            "timestamps",
            [](const py::object &self) {
                const Track &t = self.cast<const Track &>();
                return view(self, t.timestamps().data(), {t.sampleCount()}, {py::ssize_t(sizeof(double))},
                            py::dtype::of<double>());
            },
            "seconds, one per frame, non-decreasing")
        .def_property_readonly(
            "valid",
            [](const py::object &self) {
                const Track &t = self.cast<const Track &>();
                return view(self, t.validity().data(), {t.sampleCount()}, {1}, py::dtype("bool"));
            },
            "False where the source said the frame is not usable (OpenFace: tracking lost)")
        .def_property_readonly("channels", [](const Track &t) { return strList(t.channelNames()); },
                               "canonical channel names (AU26_r, jawOpen, ...)")
        .def_property_readonly("rate", &Track::nominalRate, "the rate the source declares (or the one inferred), Hz")
        .def_property_readonly("measured_rate", &Track::measuredRate, "(T - 1) / (t_last - t_first), the paper's rate")
        .def_property_readonly("duration", &Track::duration)
        .def_property_readonly("kind", [](const Track &t) { return kindName(t.kind()); })
        .def_property_readonly("source",
                               [](const Track &t) {
                                   py::dict d;
                                   d["path"] = str(t.source().path);
                                   d["format"] = str(t.source().format);
                                   d["notes"] = str(t.source().notes);
                                   return d;
                               })
        .def("__len__", &Track::sampleCount)
        .def("__repr__",
             [](const Track &t) {
                 return "<aubs.Track " + std::to_string(t.sampleCount()) + " frames x " + std::to_string(t.channelCount()) +
                        " channels at " + std::to_string(t.nominalRate()) + " Hz from '" + str(t.source().path) + "'>";
             })
        .def_static("from_numpy", &fromNumpy, py::arg("values"), py::arg("channels"), py::arg("rate") = 60.0,
                    py::arg("timestamps") = py::none(), py::arg("kind") = "blend_shapes",
                    "A track from a frames x channels array (copied into the track).");

    m.def(
        "read",
        [](const py::object &path, const std::optional<std::string> &format, double rate) {
            const QString p = qstr(py::str(py::module_::import("os").attr("fspath")(path)));
            const Format f = formatArgument(format);
            const ReadOptions options = readOptions(rate);
            py::gil_scoped_release release;
            return std::make_shared<Track>(readTrack(p, f, options));
        },
        py::arg("path"), py::arg("format") = py::none(), py::arg("rate") = 0.0,
        "Reads any track file (format detected from the content unless given); rate > 0 overrides the "
        "file's. Raises aubs.FileError naming the file, line and column.");

    m.def(
        "read_many",
        [](const std::vector<py::object> &paths, int jobs, const std::optional<std::string> &format, double rate) {
            QStringList list;
            for (const py::object &p : paths)
                list << qstr(py::str(py::module_::import("os").attr("fspath")(p)));
            BatchLoadOptions options;
            options.jobs = jobs;
            options.format = formatArgument(format);
            options.read = readOptions(rate);
            std::vector<LoadedTrack> loaded;
            {
                py::gil_scoped_release release;
                loaded = loadTracks(list, options);
            }
            std::vector<TrackPtr> out;
            for (const LoadedTrack &l : loaded) {
                if (l.error)
                    throw *l.error;
                out.push_back(std::const_pointer_cast<Track>(l.track));
            }
            return out;
        },
        py::arg("paths"), py::arg("jobs") = 0, py::arg("format") = py::none(), py::arg("rate") = 0.0,
        "Reads many files on the library's threads (jobs <= 0: one per core), in the order given. "
        "Raises aubs.FileError for the first file that cannot be read.");
}

}  // namespace aubs::python
