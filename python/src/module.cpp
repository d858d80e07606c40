// _aubs: the compiled half of the `aubs` Python package (python/aubs/__init__.py).

#include "bindings.h"

PYBIND11_MODULE(_aubs, m)
{
    m.doc() = "aubs-studio's core: readers, lag, metrics, inference, ELAN files (see the aubs package).";
    m.attr("__version__") = AUBS_VERSION;
    aubs::python::registerErrors(m);
    aubs::python::registerTracks(m);
    aubs::python::registerAlign(m);
    aubs::python::registerMetrics(m);
    aubs::python::registerModels(m);
    aubs::python::registerAnnotations(m);
    aubs::python::registerTraining(m);
}
