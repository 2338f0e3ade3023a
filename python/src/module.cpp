// fuzzytrack._core: the compiled half of the Python package fuzzytrack (python/fuzzytrack/).
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "The exact fuzzy-logic engine of fuzzytrack (compiled part; import fuzzytrack instead).";
  fuzzytrack_python::bind_errors(m);
  fuzzytrack_python::bind_engine(m);
  fuzzytrack_python::bind_evaluate(m);
  fuzzytrack_python::bind_explain(m);
#ifdef FUZZYTRACK_PYTHON_ROBOT
  auto robot = m.def_submodule("robot", "The trajectory-tracking experiment of fuzzytrack's robot part.");
  fuzzytrack_python::bind_robot(robot);
#endif
}
