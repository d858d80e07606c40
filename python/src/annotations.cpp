// aubs.eaf: ELAN files read and written by the studio's own reader and writer (core/annotation),
// tiers as lists of (start, end, label, text) in seconds, everything else of the file (media,
// vocabularies, linguistic types, header) kept for the next write.

#include "bindings.h"

#include "core/annotation/eaf.h"

#include <pybind11/stl.h>

namespace aubs::python {

namespace {

using annotation::AnnotationSet;
using annotation::Tier;

py::list tierRows(const Tier &t)
{
    py::list rows;
    for (const annotation::Annotation &a : t.annotations())
        rows.append(py::make_tuple(a.start, a.end, str(a.label), str(a.text)));
    return rows;
}

}  // namespace

void registerAnnotations(py::module_ &m)
{
    py::module_ eaf = m.def_submodule("eaf", "ELAN .eaf files (EAF 3.0) read and written as the studio does.");

    py::class_<AnnotationSet, std::shared_ptr<AnnotationSet>>(eaf, "Annotations",
                                                               "Tiers of timed annotations, as an .eaf holds them.")
        .def(py::init<>())
        .def_property_readonly("tiers",
                               [](const AnnotationSet &s) {
                                   py::list names;
                                   for (const Tier &t : s.tiers)
                                       names.append(str(t.name));
                                   return names;
                               })
        .def(
            "tier",
            [](const AnnotationSet &s, const std::string &name) {
                const Tier *t = s.tier(qstr(name));
                if (!t)
                    throw py::key_error("no tier named '" + name + "'");
                return tierRows(*t);
            },
            py::arg("name"), "The tier's annotations as (start, end, label, text), seconds, in time order.")
        .def(
            "add_tier",
            [](AnnotationSet &s, const std::string &name, const std::vector<py::tuple> &rows, const std::string &kind) {
                const auto k = annotation::tierKindFromId(qstr(kind));
                if (!k)
                    throw py::value_error("kind must be 'interval', 'point' or 'facs', got '" + kind + "'");
                Tier t(qstr(name), *k);
                std::vector<annotation::Annotation> list;
                for (const py::tuple &r : rows) {
                    if (r.size() < 3 || r.size() > 4)
                        throw py::value_error("an annotation is (start, end, label) or (start, end, label, text)");
                    annotation::Annotation a;
                    a.start = r[0].cast<double>();
                    a.end = r[1].cast<double>();
                    if (!std::isfinite(a.start) || !std::isfinite(a.end) || a.end < a.start || a.start < 0)
                        throw py::value_error("an annotation needs 0 <= start <= end, finite seconds");
                    a.label = qstr(r[2].cast<std::string>());
                    if (r.size() == 4)
                        a.text = qstr(r[3].cast<std::string>());
                    list.push_back(std::move(a));
                }
                t.assign(std::move(list));
                s.addTier(std::move(t));
            },
            py::arg("name"), py::arg("annotations"), py::arg("kind") = "interval")
        .def("__len__", &AnnotationSet::annotationCount)
        .def("__repr__", [](const AnnotationSet &s) {
            return "<aubs.eaf.Annotations " + std::to_string(s.tiers.size()) + " tiers, " +
                   std::to_string(s.annotationCount()) + " annotations>";
        });

    eaf.def(
        "read",
        [](const py::object &path) {
            const QString p = qstr(py::str(py::module_::import("os").attr("fspath")(path)));
            py::gil_scoped_release release;
            return std::make_shared<AnnotationSet>(annotation::readEaf(p));
        },
        py::arg("path"), "Reads an .eaf. Raises aubs.FileError naming the file, line and column.");
    eaf.def(
        "write",
        [](const AnnotationSet &s, const py::object &path) {
            const QString p = qstr(py::str(py::module_::import("os").attr("fspath")(path)));
            py::gil_scoped_release release;
            annotation::writeEaf(s, p);
        },
        py::arg("annotations"), py::arg("path"), "Writes an .eaf atomically. Raises aubs.FileError.");
}

}  // namespace aubs::python
