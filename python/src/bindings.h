#pragma once
// The parts of the _aubs extension module (python/aubs/__init__.py is its public face). Each
// register* adds one area's classes and functions; conversions shared between areas live here.

#include "core/model/track.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <QString>
#include <QStringList>

#include <memory>

namespace aubs::python {

namespace py = pybind11;

inline QString qstr(const std::string &s) { return QString::fromStdString(s); }
inline std::string str(const QString &s) { return s.toStdString(); }
py::list strList(const QStringList &list);
QStringList qstrList(const std::vector<std::string> &list);

// Tracks are shared with Python: the NumPy views of a Track keep it alive through their base.
using TrackPtr = std::shared_ptr<Track>;
// A Track argument: a Track object, or a path read with format detection (GIL released).
TrackPtr trackArgument(const py::object &trackOrPath);

void registerErrors(py::module_ &m);
void registerTracks(py::module_ &m);
void registerAlign(py::module_ &m);
void registerMetrics(py::module_ &m);
void registerModels(py::module_ &m);
void registerAnnotations(py::module_ &m);
void registerTraining(py::module_ &m);

}  // namespace aubs::python
