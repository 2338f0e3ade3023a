#pragma once
// The points an Engine method is given (x of evaluate and explain), as rows of float64.
#include <pybind11/numpy.h>

#include <cstddef>

#include "engine.hpp"

namespace fuzzytrack_python {

/// x as a C-contiguous float64 array of `rows` rows of the engine's input count.
struct Points {
  pybind11::array data;   ///< keeps the values alive: x itself, or its converted copy
  const double* values = nullptr;
  std::size_t rows = 0;
  bool single = false;    ///< x had shape (n_inputs,): one point, results without the row axis
};

/// Checks and converts x: any real array-like (ints, floats of any width) of shape (n_inputs,)
/// or (n, n_inputs), any memory order; used in place when it is already a C-contiguous, aligned,
/// native float64 ndarray.
/// @throws TypeError (not numbers: None, strings, complex, bool, objects) or ValueError (a shape
/// other than those two), naming the expected shape.
Points points_of(const PyEngine& engine, pybind11::handle x);

/// fuzzytrack.Status(status), the IntEnum member.
pybind11::object status_object(fuzzy::Status status);

}  // namespace fuzzytrack_python
