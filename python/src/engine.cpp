// fuzzytrack.Engine: load an engine file and evaluate it on NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/description.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

void bind_engine(py::module_& m) {
  py::class_<fuzzy::Engine>(m, "Engine", "An immutable, validated fuzzy engine.")
      .def_property_readonly("name", [](const fuzzy::Engine& e) { return e.spec().name; })
      .def(
          "evaluate",
          [](const fuzzy::Engine& e, const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
            const auto ni = static_cast<py::ssize_t>(e.input_count());
            const auto no = static_cast<py::ssize_t>(e.output_count());
            const bool single = x.ndim() == 1;
            const py::ssize_t rows = single ? 1 : x.shape(0);
            py::array_t<double> out = single ? py::array_t<double>(no) : py::array_t<double>({rows, no});
            e.evaluate_batch({x.data(), static_cast<std::size_t>(rows * ni)},
                             {out.mutable_data(), static_cast<std::size_t>(rows * no)}, 1u);
            return out;
          },
          py::arg("x"));
  m.def("load", [](const std::string& path) { return fuzzy::Engine(fuzzy::read_any_engine(path)); },
        py::arg("path"), "Reads an engine file (any format the fuzzy program reads).");
}

}  // namespace fuzzytrack_python
