#pragma once
// The parts of the module fuzzytrack._core, one function per source file of python/src/.
#include <pybind11/pybind11.h>

namespace fuzzytrack_python {

/// fuzzytrack.Error (file, line, column, message) and the translation of fuzzy::Error into it
/// (errors.cpp).
void bind_errors(pybind11::module_& m);
/// Engine (its variables, rules, calls by name, save), Term, Variable, load, loads (engine.cpp).
void bind_engine(pybind11::module_& m);
/// Engine.evaluate and Status (evaluate.cpp); after bind_engine.
void bind_evaluate(pybind11::module_& m);
/// Engine.explain and Engine.surface (explain.cpp); after bind_evaluate.
void bind_explain(pybind11::module_& m);
/// The submodule fuzzytrack._core.robot: Scenario, simulate (robot.cpp).
void bind_robot(pybind11::module_& robot);

}  // namespace fuzzytrack_python
