// aubs.FileError: the core's FileError as a ValueError subclass carrying path, line, column and
// message, so a notebook can tell which cell of which file was wrong. Other errors of the core
// (std::invalid_argument, std::runtime_error) become ValueError and RuntimeError (pybind11's
// defaults): an interpreter never crashes on bad input.

#include "bindings.h"

#include "core/io/file_error.h"

namespace aubs::python {

void registerErrors(py::module_ &m)
{
    static py::exception<FileError> fileError(m, "FileError", PyExc_ValueError);
    fileError.doc() = "A file could not be read or written: .path, .line and .column (1-based, 0 when not "
                      "applicable) and .message say where and why; str() is 'path:line:column: message'.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const FileError &e) {
            py::object error = py::reinterpret_borrow<py::object>(fileError.ptr())(py::str(e.what()));
            error.attr("path") = str(e.path());
            error.attr("line") = e.line();
            error.attr("column") = e.column();
            error.attr("message") = str(e.message());
            PyErr_SetObject(fileError.ptr(), error.ptr());
        }
    });
}

}  // namespace aubs::python
