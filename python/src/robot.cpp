// fuzzytrack.robot: the scenario files and the simulation of robot/.
#include "bindings.hpp"

namespace py = pybind11;

namespace fuzzytrack_python {

void bind_robot(py::module_& robot) { (void)robot; }

}  // namespace fuzzytrack_python
