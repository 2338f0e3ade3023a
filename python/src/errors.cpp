// fuzzy::Error as the Python exception fuzzytrack.Error, with the position in the user's file.
#include <exception>

#include "bindings.hpp"
#include "fuzzy/error.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

void bind_errors(py::module_& m) {
  // The class itself is Python (python/fuzzytrack/_errors.py would be the alternative); built here
  // so that _core alone can raise it. Attributes: message, file, line, column (None when unknown).
  static py::exception<fuzzy::Error> error(m, "Error", PyExc_ValueError);
  error.doc() =
      "An error in an engine file or an engine description: str(e) is 'file:line:column: error: "
      "message' with the offending line; e.message, e.file, e.line, e.column (None when unknown).";
  error.attr("__module__") = "fuzzytrack";  // the public name, fuzzytrack.Error
  for (const char* attribute : {"message", "file", "line", "column"}) error.attr(attribute) = py::none();
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const fuzzy::Error& e) {
      py::object instance = py::handle(error.ptr())(py::str(e.what()));
      instance.attr("message") = py::str(e.message());
      const auto& where = e.location();
      instance.attr("file") = where && !where->file.empty() ? py::object(py::str(where->file)) : py::none();
      instance.attr("line") = where && where->line > 0 ? py::object(py::int_(where->line)) : py::none();
      instance.attr("column") = where && where->column > 0 ? py::object(py::int_(where->column)) : py::none();
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });
}

}  // namespace fuzzytrack_python
